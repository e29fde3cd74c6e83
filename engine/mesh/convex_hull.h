#pragma once
// Convex hulls of segment meshes, the collision shapes a physics backend builds from the same
// meshes the renderer draws (Bullet's btConvexHullShape takes the vertex set).
#include <cstddef>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace blaberus::mesh {

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  TriangleMesh surface;  // the hull as triangles (outward normals), for drawing and volume
};

// The exact convex hull of the mesh's vertices (Bullet's btConvexHullComputer).
ConvexHull convex_hull(const TriangleMesh& m);

// A simplified hull of at most about `max_vertices` vertices for collision: the exact hull,
// then, when it has more, Bullet's btShapeHull (support points in 42 fixed directions) on it.
// Every vertex is a vertex of the exact hull, so the simplified hull lies inside it.
ConvexHull simplified_hull(const TriangleMesh& m, std::size_t max_vertices = 42);

}  // namespace blaberus::mesh
