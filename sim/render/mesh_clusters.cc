#include "sim/render/mesh_clusters.h"

#include <algorithm>
#include <cstddef>

namespace gaitbench::sim {

namespace {

struct Split {
  const std::vector<Eigen::Vector3f>& centroids;
  size_t max_triangles;
  std::vector<std::pair<size_t, size_t>>& parts;  // [begin, end) into `order`

  void operator()(std::vector<uint32_t>& order, size_t begin, size_t end) const {
    if (end - begin <= max_triangles) {
      parts.emplace_back(begin, end);
      return;
    }
    Eigen::Vector3f lo = centroids[order[begin]];
    Eigen::Vector3f hi = lo;
    for (size_t i = begin; i < end; ++i) {
      lo = lo.cwiseMin(centroids[order[i]]);
      hi = hi.cwiseMax(centroids[order[i]]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const size_t middle = begin + (end - begin) / 2;
    // Ties broken by triangle number, so the split does not depend on the library's nth_element.
    std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin),
                     order.begin() + static_cast<std::ptrdiff_t>(middle),
                     order.begin() + static_cast<std::ptrdiff_t>(end), [&](uint32_t a, uint32_t b) {
                       const float ca = centroids[a][axis];
                       const float cb = centroids[b][axis];
                       return ca < cb || (ca == cb && a < b);
                     });
    (*this)(order, begin, middle);
    (*this)(order, middle, end);
  }
};

}  // namespace

std::vector<MeshCluster> cluster_triangles(const std::vector<Eigen::Vector3f>& positions,
                                           std::vector<uint32_t>& indices, int max_triangles,
                                           const std::vector<uint32_t>& group_of_triangle) {
  const size_t triangles = indices.size() / 3;
  std::vector<MeshCluster> clusters;
  if (triangles == 0) return clusters;
  std::vector<Eigen::Vector3f> centroids(triangles);
  std::vector<uint32_t> order(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    centroids[t] = (positions[indices[3 * t]] + positions[indices[3 * t + 1]] +
                    positions[indices[3 * t + 2]]) /
                   3.0f;
    order[t] = static_cast<uint32_t>(t);
  }
  auto group = [&](uint32_t t) { return group_of_triangle.empty() ? 0u : group_of_triangle[t]; };
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return group(a) < group(b); });
  std::vector<std::pair<size_t, size_t>> parts;
  const Split split{centroids, static_cast<size_t>(std::max(max_triangles, 1)), parts};
  for (size_t begin = 0; begin < triangles;) {
    size_t end = begin + 1;
    while (end < triangles && group(order[end]) == group(order[begin])) ++end;
    split(order, begin, end);
    begin = end;
  }
  for (auto& [begin, end] : parts) {
    std::sort(order.begin() + static_cast<std::ptrdiff_t>(begin),
              order.begin() + static_cast<std::ptrdiff_t>(end));
  }
  std::sort(parts.begin(), parts.end(),
            [&](const auto& a, const auto& b) { return order[a.first] < order[b.first]; });
  std::vector<uint32_t> reordered;
  reordered.reserve(indices.size());
  for (const auto& [begin, end] : parts) {
    MeshCluster cluster;
    cluster.first_index = static_cast<uint32_t>(reordered.size());
    cluster.group = group(order[begin]);
    Eigen::Vector3f lo = positions[indices[3 * order[begin]]];
    Eigen::Vector3f hi = lo;
    for (size_t i = begin; i < end; ++i) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = indices[3 * order[i] + static_cast<size_t>(k)];
        reordered.push_back(v);
        lo = lo.cwiseMin(positions[v]);
        hi = hi.cwiseMax(positions[v]);
      }
    }
    cluster.index_count = static_cast<uint32_t>(reordered.size()) - cluster.first_index;
    cluster.box_min = lo.cast<double>();
    cluster.box_max = hi.cast<double>();
    clusters.push_back(cluster);
  }
  indices.swap(reordered);
  return clusters;
}

}  // namespace gaitbench::sim
