#include "sim/render/prepared_mesh.h"

#include <climits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "sim/core/errors.h"

namespace gaitbench::sim {

namespace {

// Triangles per cluster for culling parts of a mesh outside the view (mesh_clusters.h): small
// enough that a 1 m floor tile's worth of triangles can go, large enough that the per-cluster box
// test and draw range stay cheap next to the vertex work they save.
constexpr int kClusterTriangles = 64;

// Closed and consistently wound: with vertices identified by position (builders duplicate vertices
// along seams to carry different normals), every directed edge occurs once and its reverse once.
// Then a ray from outside always meets a front face first, so culling back faces is invisible.
bool closed_and_oriented(const TriangleMesh& mesh) {
  if (mesh.indices.empty()) return false;
  const std::vector<uint32_t> canonical = vertex_ids_by_position(mesh).of_vertex;
  std::unordered_map<uint64_t, int> edges;
  edges.reserve(mesh.indices.size());
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t v[3] = {canonical[mesh.indices[3 * t]], canonical[mesh.indices[3 * t + 1]],
                           canonical[mesh.indices[3 * t + 2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) return false;  // degenerate: be safe
    for (int e = 0; e < 3; ++e) {
      const uint64_t key = (static_cast<uint64_t>(v[e]) << 32) | v[(e + 1) % 3];
      if (++edges[key] > 1) return false;
    }
  }
  for (const auto& [key, count] : edges) {
    const uint64_t reverse = (key << 32) | (key >> 32);
    if (edges.find(reverse) == edges.end()) return false;
  }
  return true;
}

}  // namespace

PreparedMesh prepare_mesh(const TriangleMesh& mesh) {
  try {
    mesh.check();
  } catch (const std::logic_error& e) {
    throw InputError(std::string("mesh: ") + e.what());
  }
  if (mesh.indices.size() > static_cast<size_t>(INT_MAX)) {
    throw InputError("mesh: more indices than glDrawElements can draw");
  }
  PreparedMesh prepared;
  prepared.mesh = &mesh;
  MeshComponents parts = find_components(mesh);
  prepared.components = std::move(parts.components);
  prepared.indices = mesh.indices;
  prepared.clusters =
      cluster_triangles(mesh.positions, prepared.indices, kClusterTriangles, parts.of_triangle);
  prepared.closed = closed_and_oriented(mesh);
  prepared.flat = find_flat_rectangle(mesh);
  if (!mesh.positions.empty()) {
    Eigen::Vector3f lo = mesh.positions[0];
    Eigen::Vector3f hi = mesh.positions[0];
    for (const Eigen::Vector3f& p : mesh.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    prepared.box_min = lo.cast<double>();
    prepared.box_max = hi.cast<double>();
  }
  return prepared;
}

}  // namespace gaitbench::sim
