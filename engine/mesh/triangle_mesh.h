#pragma once
// An indexed triangle mesh with per-vertex normals, in metres: what the renderer draws, the
// URDF export refers to and the collision shapes are built from.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace blaberus::mesh {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  // one per vertex, unit length
  std::vector<std::array<std::uint32_t, 3>> triangles;

  bool empty() const { return triangles.empty(); }
  Eigen::AlignedBox3d bounds() const;
  // Appends `other` moved by `t` (normals rotated with it).
  void append(const TriangleMesh& other, const Eigen::Affine3d& t = Eigen::Affine3d::Identity());
  // Flat normals: each triangle gets its own three vertices (sharp edges for boxes).
  void recompute_normals();
  double surface_area() const;
  // Signed volume by the divergence theorem; positive for a closed mesh with outward normals.
  double volume() const;
};

// Distance from p to the nearest point of the mesh's surface, 0 when p lies inside it (by the
// winding number, meaningful for a closed mesh) [same unit as the vertices].
double distance_to(const TriangleMesh& m, const Eigen::Vector3d& p);

// Why the mesh is not a closed, consistently wound 2-manifold (empty if it is): with vertices at
// the same position taken as one, every edge must belong to exactly two triangles that run it in
// opposite directions. Counts edges used once (a hole), more than twice (faces that touch) and
// twice the same way (a winding conflict).
std::string manifold_problems(const TriangleMesh& m);

// Primitives the generator builds segments from (outward normals, closed).
TriangleMesh box(const Eigen::Vector3d& half_extents);
// A cylinder of `radius` from `a` to `b`, `sides` facets around.
TriangleMesh cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int sides = 20);
TriangleMesh sphere(double radius, int rings = 10, int sectors = 20);

}  // namespace blaberus::mesh
