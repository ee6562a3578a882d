#pragma once
// The connected parts of a mesh and which of them are closed, so that back faces can be culled
// part by part. A ray from a camera outside a closed, consistently wound surface meets one of its
// front faces before any of its back faces, whatever else is in the scene; so a part's back faces
// may be culled while the camera, with its near-plane rectangle, is outside that part's box. The
// rollator is one mesh of closed tubes, and the camera rides on it: the tubes it is near (or on)
// stay two-sided, the others are culled, where the whole mesh could only be drawn two-sided.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sim/core/mesh.h"

namespace gaitbench::sim {

struct MeshComponent {
  bool closed = false;  // every edge shared by exactly two of its triangles, wound oppositely
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();  // bounding box, mesh frame
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
};

struct MeshComponents {
  std::vector<uint32_t> of_triangle;  // component of each triangle
  std::vector<MeshComponent> components;
};

// One id per distinct vertex position (-0 and +0 alike), numbered in the order of first
// appearance: builders duplicate vertices along seams to carry different normals, and both the
// part search and the renderer's closedness test must see through that.
struct PositionIds {
  std::vector<uint32_t> of_vertex;  // id of each vertex's position
  uint32_t count = 0;               // distinct positions
};
PositionIds vertex_ids_by_position(const TriangleMesh& mesh);

// Triangles are connected through shared vertex positions (builders duplicate vertices along
// seams to carry different normals). Components are numbered in the order of their first triangle.
// A degenerate triangle (two corners at one position) makes its component open.
MeshComponents find_components(const TriangleMesh& mesh);

}  // namespace gaitbench::sim
