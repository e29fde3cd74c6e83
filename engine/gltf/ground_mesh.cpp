#include "gltf/ground_mesh.h"

#include <algorithm>
#include <cmath>

namespace blaberus::gltf {

mesh::TriangleMesh ground_plane(const Eigen::AlignedBox2d& area, double z) {
  mesh::TriangleMesh m;
  const Eigen::Vector2d a = area.min(), b = area.max();
  for (const auto& [x, y] : {std::pair{a.x(), a.y()}, {b.x(), a.y()}, {b.x(), b.y()}, {a.x(), b.y()}}) {
    m.vertices.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    m.normals.emplace_back(0.f, 0.f, 1.f);
  }
  m.triangles = {{0, 1, 2}, {0, 2, 3}};  // counter-clockwise seen from above
  return m;
}

mesh::TriangleMesh terrain_mesh(const sim::Terrain& terrain, const Eigen::AlignedBox2d& area, double spacing, std::size_t max_vertices) {
  const Eigen::Vector2d size = area.sizes();
  auto cells = [&](double s) { return Eigen::Vector2i(std::max(1, static_cast<int>(std::ceil(size.x() / s))), std::max(1, static_cast<int>(std::ceil(size.y() / s)))); };
  Eigen::Vector2i n = cells(spacing);
  while (static_cast<std::size_t>(n.x() + 1) * static_cast<std::size_t>(n.y() + 1) > max_vertices) n = cells(spacing *= 1.25);
  mesh::TriangleMesh m;
  for (int j = 0; j <= n.y(); ++j)
    for (int i = 0; i <= n.x(); ++i) {
      const double x = area.min().x() + size.x() * i / n.x(), y = area.min().y() + size.y() * j / n.y();
      m.vertices.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(terrain.height(x, y)));
      m.normals.push_back(terrain.normal(x, y).normalized().cast<float>());
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n.x() + 1) + i); };
  for (int j = 0; j < n.y(); ++j)
    for (int i = 0; i < n.x(); ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

}  // namespace blaberus::gltf
