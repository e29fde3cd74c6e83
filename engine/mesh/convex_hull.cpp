#include "mesh/convex_hull.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <LinearMath/btConvexHullComputer.h>

#include "common/errors.h"

namespace blaberus::mesh {
namespace {

ConvexHull hull_of_points(const std::vector<double>& xyz) {
  btConvexHullComputer c;
  const auto n = static_cast<int>(xyz.size() / 3);
  if (c.compute(xyz.data(), 3 * static_cast<int>(sizeof(double)), n, 0, 0) < 0 || c.vertices.size() < 4)
    throw InputError("a convex hull needs points that span a volume (got " + std::to_string(n) + " points)");
  ConvexHull h;
  for (int i = 0; i < c.vertices.size(); ++i) h.vertices.emplace_back(c.vertices[i].x(), c.vertices[i].y(), c.vertices[i].z());
  for (const auto& v : h.vertices) h.surface.vertices.push_back(v.cast<float>());
  h.surface.normals.assign(h.surface.vertices.size(), Eigen::Vector3f::UnitZ());
  // Each face is a convex polygon given by its edge ring: fan-triangulate it.
  for (int f = 0; f < c.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &c.edges[c.faces[f]];
    const int a = first->getSourceVertex();
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    while (e->getTargetVertex() != a) {
      h.surface.triangles.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(e->getSourceVertex()),
                                     static_cast<std::uint32_t>(e->getTargetVertex())});
      e = e->getNextEdgeOfFace();
    }
  }
  h.surface.recompute_normals();
  return h;
}

}  // namespace

ConvexHull convex_hull(const TriangleMesh& m) {
  std::vector<double> xyz;
  xyz.reserve(3 * m.vertices.size());
  for (const auto& v : m.vertices) xyz.insert(xyz.end(), {v.x(), v.y(), v.z()});
  return hull_of_points(xyz);
}

ConvexHull simplified_hull(const TriangleMesh& m, std::size_t max_vertices) {
  ConvexHull exact = convex_hull(m);
  if (exact.vertices.size() <= max_vertices) return exact;
  btConvexHullShape shape;
  for (const auto& v : exact.vertices) shape.addPoint(btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())), false);
  shape.recalcLocalAabb();
  shape.setMargin(0);
  btShapeHull reduce(&shape);
  reduce.buildHull(0);
  std::vector<double> xyz;
  for (int i = 0; i < reduce.numVertices(); ++i) {
    const btVector3& p = reduce.getVertexPointer()[i];
    xyz.insert(xyz.end(), {static_cast<double>(p.x()), static_cast<double>(p.y()), static_cast<double>(p.z())});
  }
  return hull_of_points(xyz);
}

}  // namespace blaberus::mesh
