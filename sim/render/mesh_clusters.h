#pragma once
// Spatial clusters of a mesh's triangles, so that a renderer can skip the parts of a large mesh
// that lie outside the view: the world's floor is one mesh of 1 m tiles (3200 triangles for a
// 40 m floor) of which a rollator-mounted Kinect sees a few square metres, and llvmpipe shades
// and clips every vertex it is handed on the calling thread.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace gaitbench::sim {

struct MeshCluster {
  uint32_t first_index = 0;  // into the reordered index array
  uint32_t index_count = 0;  // three per triangle
  uint32_t group = 0;        // the group of all its triangles (see cluster_triangles)
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();  // bounding box of its vertices, mesh frame
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
};

// Splits the triangles of `indices` (three per triangle into `positions`) at the median centroid
// along the longest axis until each part has at most `max_triangles`, and reorders `indices` so
// that every cluster is one contiguous range. Within a cluster the triangles keep their original
// order, and the clusters follow the order of their first triangle, so a mesh small enough for
// one cluster is left exactly as it was. A cluster never mixes the groups of `group_of_triangle`
// (one entry per triangle; empty: all in group 0), e.g. a mesh's connected components.
// Deterministic. Requires max_triangles >= 1.
std::vector<MeshCluster> cluster_triangles(const std::vector<Eigen::Vector3f>& positions,
                                           std::vector<uint32_t>& indices, int max_triangles,
                                           const std::vector<uint32_t>& group_of_triangle = {});

}  // namespace gaitbench::sim
