#include "sim/render/flat_rectangle.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "sim/render/mesh_components.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GAITBENCH_FLAT_RECTANGLE_X86 1
#endif

namespace gaitbench::sim {

std::optional<FlatRectangle> find_flat_rectangle(const TriangleMesh& mesh) {
  if (mesh.indices.empty() || mesh.positions.empty()) return std::nullopt;
  const float z = mesh.positions[0].z();
  const uint8_t label = mesh.labels[0];
  float x_lo = mesh.positions[0].x(), x_hi = x_lo;
  float y_lo = mesh.positions[0].y(), y_hi = y_lo;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f& p = mesh.positions[i];
    if (p.z() != z || mesh.labels[i] != label) return std::nullopt;
    x_lo = std::min(x_lo, p.x());
    x_hi = std::max(x_hi, p.x());
    y_lo = std::min(y_lo, p.y());
    y_hi = std::max(y_hi, p.y());
  }
  if (!(x_hi > x_lo) || !(y_hi > y_lo)) return std::nullopt;
  const std::vector<uint32_t> id = vertex_ids_by_position(mesh).of_vertex;
  std::unordered_map<uint64_t, int> edges;
  edges.reserve(mesh.indices.size());
  double area = 0.0;
  int winding = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t* v = &mesh.indices[3 * t];
    const Eigen::Vector3d p0 = mesh.positions[v[0]].cast<double>();
    const Eigen::Vector3d e1 = mesh.positions[v[1]].cast<double>() - p0;
    const Eigen::Vector3d e2 = mesh.positions[v[2]].cast<double>() - p0;
    const double twice_area = e1.x() * e2.y() - e1.y() * e2.x();
    const int sign = twice_area > 0.0 ? 1 : (twice_area < 0.0 ? -1 : 0);
    if (sign == 0 || (winding != 0 && sign != winding)) return std::nullopt;
    winding = sign;
    area += 0.5 * std::abs(twice_area);
    for (int e = 0; e < 3; ++e) {
      const uint64_t key = (static_cast<uint64_t>(id[v[e]]) << 32) | id[v[(e + 1) % 3]];
      if (++edges[key] > 1) return std::nullopt;
    }
  }
  // An edge without its reverse is on the outline, which must be the bounding rectangle's border.
  const auto on_border = [&](const Eigen::Vector3f& p, const Eigen::Vector3f& q) {
    return (p.x() == x_lo && q.x() == x_lo) || (p.x() == x_hi && q.x() == x_hi) ||
           (p.y() == y_lo && q.y() == y_lo) || (p.y() == y_hi && q.y() == y_hi);
  };
  std::vector<uint32_t> vertex_of(id.size() + 1);
  for (size_t i = 0; i < id.size(); ++i) vertex_of[id[i]] = static_cast<uint32_t>(i);
  for (const auto& [key, count] : edges) {
    const uint64_t reverse = (key << 32) | (key >> 32);
    if (edges.count(reverse) != 0) continue;
    if (!on_border(mesh.positions[vertex_of[key >> 32]],
                   mesh.positions[vertex_of[key & 0xffffffffu]])) {
      return std::nullopt;
    }
  }
  const double box_area = (static_cast<double>(x_hi) - static_cast<double>(x_lo)) *
                          (static_cast<double>(y_hi) - static_cast<double>(y_lo));
  if (std::abs(area - box_area) > 1e-6 * box_area) return std::nullopt;
  return FlatRectangle{
      .x_min_m = x_lo, .x_max_m = x_hi, .y_min_m = y_lo, .y_max_m = y_hi, .z_m = z, .label = label};
}

namespace {

// c0 + cu u + cv v over pixel centres.
struct Affine {
  double c0 = 0.0, cu = 0.0, cv = 0.0;
  Affine operator-(const Affine& o) const { return {c0 - o.c0, cu - o.cu, cv - o.cv}; }
  Affine operator*(double s) const { return {c0 * s, cu * s, cv * s}; }
};

// n . r(u, v) for the ray r = ((u - cx) / fx, (v - cy) / fy, 1) through a pixel centre.
Affine dot_ray(const Eigen::Vector3d& n, const PinholeCamera& K) {
  return {n.z() - n.x() * K.cx / K.fx - n.y() * K.cy / K.fy, n.x() / K.fx, n.y() / K.fy};
}

// Where the row's window depth d(u) = d0 + du (u - begin) >= the depth there and > 0, writes d
// and the label. Every path does the same float operations per pixel: the same bits.
void composite_row_scalar(float* depth, uint8_t* labels, int begin, int from, int end, float d0,
                          float du, uint8_t label) {
  for (int u = from; u < end; ++u) {
    const float d = d0 + du * static_cast<float>(u - begin);
    if (d >= depth[u] && d > 0.0f) {
      depth[u] = d;
      labels[u] = label;
    }
  }
}

#if defined(GAITBENCH_FLAT_RECTANGLE_X86)
__attribute__((target("avx"))) int composite_row_avx(float* depth, uint8_t* labels, int begin,
                                                     int end, float d0, float du, uint8_t label) {
  const __m256 vd0 = _mm256_set1_ps(d0);
  const __m256 vdu = _mm256_set1_ps(du);
  const __m256 zero = _mm256_setzero_ps();
  __m256 k = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 eight = _mm256_set1_ps(8.0f);
  int u = begin;
  for (; u + 8 <= end; u += 8) {
    const __m256 d = _mm256_add_ps(vd0, _mm256_mul_ps(vdu, k));
    k = _mm256_add_ps(k, eight);
    const __m256 old = _mm256_loadu_ps(depth + u);
    const __m256 take =
        _mm256_and_ps(_mm256_cmp_ps(d, old, _CMP_GE_OQ), _mm256_cmp_ps(d, zero, _CMP_GT_OQ));
    const int mask = _mm256_movemask_ps(take);
    if (mask == 0) continue;
    // max(d, old) is d where it is taken (d >= old, d > 0) and otherwise old (old >= 0 >= d, or
    // equal), and returns old on equality; it compiles to one instruction where GCC 12 expands a
    // blend on a compare into scalar branches.
    _mm256_storeu_ps(depth + u, _mm256_max_ps(d, old));
    if (mask == 0xff) {
      std::memset(labels + u, label, 8);
    } else {
      for (int i = 0; i < 8; ++i) {
        if (mask & (1 << i)) labels[u + i] = label;
      }
    }
  }
  return u;
}
#endif

}  // namespace

void composite_flat_rectangle(const FlatRectangle& rect, const Pose& X_CM,
                              const PinholeCamera& camera, float a, float b, float* depth,
                              uint8_t* labels) {
  // In the optical frame: the plane's normal n and a point O' on it, the rectangle's axes e1, e2
  // and the mesh origin O. A pixel's ray r meets the plane at z = h / (n . r), h = n . O', so
  // q = 1 / z = (n . r) / h is affine in (u, v), and so are window depth a + b q and, times q > 0,
  // the hit's rectangle coordinates: x = z (e1 . r) - e1 . O, so q x = e1 . r - (e1 . O) q.
  const Eigen::Matrix3d R = X_CM.linear();
  const Eigen::Vector3d O = X_CM.translation();
  const Eigen::Vector3d n = R.col(2);
  const double h = n.dot(O + rect.z_m * n);
  if (h == 0.0) return;  // the camera lies in the plane: seen edge-on, it covers no pixel
  const Affine q = dot_ray(n, camera) * (1.0 / h);
  const Affine gx = dot_ray(R.col(0), camera) - q * R.col(0).dot(O);
  const Affine gy = dot_ray(R.col(1), camera) - q * R.col(1).dot(O);
  const double da = a, db = b;
  const Affine d{da + db * q.c0, db * q.cu, db * q.cv};
  // Every constraint f >= 0: in front, within the near plane (d <= 1; d > 0 is tested per pixel,
  // against the depth there), inside the rectangle.
  const Affine constraints[] = {q,
                                Affine{1.0, 0.0, 0.0} - d,
                                gx - q * rect.x_min_m,
                                q * rect.x_max_m - gx,
                                gy - q * rect.y_min_m,
                                q * rect.y_max_m - gy};
  const int width = camera.width;
  for (int v = 0; v < camera.height; ++v) {
    double lo = 0.0, hi = width - 1.0;
    for (const Affine& f : constraints) {
      const double alpha = f.c0 + f.cv * v;
      if (f.cu == 0.0) {
        if (alpha < 0.0) hi = -1.0;
      } else if (f.cu > 0.0) {
        lo = std::max(lo, std::ceil(-alpha / f.cu));
      } else {
        hi = std::min(hi, std::floor(-alpha / f.cu));
      }
      if (!(lo <= hi)) break;
    }
    if (!(lo <= hi)) continue;
    const int begin = static_cast<int>(lo);
    const int end = static_cast<int>(hi) + 1;
    const float d0 = static_cast<float>(d.c0 + d.cu * begin + d.cv * v);
    const float du = static_cast<float>(d.cu);
    float* row_depth = depth + static_cast<size_t>(v) * static_cast<size_t>(width);
    uint8_t* row_labels = labels + static_cast<size_t>(v) * static_cast<size_t>(width);
    int done = begin;
#if defined(GAITBENCH_FLAT_RECTANGLE_X86)
    static const bool avx = __builtin_cpu_supports("avx");
    if (avx) done = composite_row_avx(row_depth, row_labels, begin, end, d0, du, rect.label);
#endif
    // The tail continues the same arithmetic: d0 + du * (u - begin).
    composite_row_scalar(row_depth, row_labels, begin, done, end, d0, du, rect.label);
  }
}

}  // namespace gaitbench::sim
