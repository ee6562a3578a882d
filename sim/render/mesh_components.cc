#include "sim/render/mesh_components.h"

#include <array>
#include <bit>
#include <numeric>
#include <unordered_map>

namespace gaitbench::sim {

namespace {

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];  // path halving
    v = parent[v];
  }
  return v;
}

}  // namespace

PositionIds vertex_ids_by_position(const TriangleMesh& mesh) {
  auto bits = [](float x) { return std::bit_cast<uint32_t>(x + 0.0f); };  // -0 and +0 alike
  struct Hash {
    size_t operator()(const std::array<uint32_t, 3>& k) const {
      return (static_cast<size_t>(k[0]) * 73856093u) ^ (static_cast<size_t>(k[1]) * 19349663u) ^
             (static_cast<size_t>(k[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<uint32_t, 3>, uint32_t, Hash> ids;
  PositionIds out;
  out.of_vertex.resize(mesh.vertex_count());
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const Eigen::Vector3f& p = mesh.positions[i];
    const std::array<uint32_t, 3> key = {bits(p.x()), bits(p.y()), bits(p.z())};
    out.of_vertex[i] = ids.try_emplace(key, static_cast<uint32_t>(ids.size())).first->second;
  }
  out.count = static_cast<uint32_t>(ids.size());
  return out;
}

MeshComponents find_components(const TriangleMesh& mesh) {
  MeshComponents out;
  const size_t triangles = mesh.triangle_count();
  if (triangles == 0) return out;
  const PositionIds ids = vertex_ids_by_position(mesh);
  const std::vector<uint32_t>& canonical = ids.of_vertex;
  // Union of the corners of every triangle.
  std::vector<uint32_t> parent(ids.count);
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t a = find_root(parent, canonical[mesh.indices[3 * t]]);
    for (int k = 1; k < 3; ++k) {
      const uint32_t b = find_root(parent, canonical[mesh.indices[3 * t + static_cast<size_t>(k)]]);
      if (a != b) parent[b] = a;
    }
  }
  // Number the components in the order of their first triangle; boxes over their corners.
  std::vector<uint32_t> number(ids.count, UINT32_MAX);
  out.of_triangle.resize(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t root = find_root(parent, canonical[mesh.indices[3 * t]]);
    if (number[root] == UINT32_MAX) {
      number[root] = static_cast<uint32_t>(out.components.size());
      MeshComponent c;
      c.closed = true;
      c.box_min = mesh.positions[mesh.indices[3 * t]].cast<double>();
      c.box_max = c.box_min;
      out.components.push_back(c);
    }
    const uint32_t c = number[root];
    out.of_triangle[t] = c;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p =
          mesh.positions[mesh.indices[3 * t + static_cast<size_t>(k)]].cast<double>();
      out.components[c].box_min = out.components[c].box_min.cwiseMin(p);
      out.components[c].box_max = out.components[c].box_max.cwiseMax(p);
    }
  }
  // Closed and consistently wound: every directed edge once, and its reverse once. Edges never
  // cross components, so one map serves all.
  std::unordered_map<uint64_t, uint32_t> edges;  // directed edge -> count
  edges.reserve(mesh.indices.size());
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t v[3] = {canonical[mesh.indices[3 * t]], canonical[mesh.indices[3 * t + 1]],
                           canonical[mesh.indices[3 * t + 2]]};
    MeshComponent& c = out.components[out.of_triangle[t]];
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) {
      c.closed = false;  // degenerate: be safe
      continue;
    }
    for (int e = 0; e < 3; ++e) {
      const uint64_t key = (static_cast<uint64_t>(v[e]) << 32) | v[(e + 1) % 3];
      if (++edges[key] > 1) c.closed = false;
    }
  }
  for (const auto& [key, count] : edges) {
    const uint64_t reverse = (key << 32) | (key >> 32);
    if (edges.find(reverse) == edges.end()) {
      const auto first = static_cast<uint32_t>(key >> 32);
      out.components[number[find_root(parent, first)]].closed = false;
    }
  }
  return out;
}

}  // namespace gaitbench::sim
