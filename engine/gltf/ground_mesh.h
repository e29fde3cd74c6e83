#pragma once
// The ground under a run as a triangle mesh, for the glTF export's --ground: a plane at the
// terrain's level, or the terrain itself (step, waves, heightfield) sampled on a grid from the
// same sim::Terrain the Bullet plant walked on, so the file shows the ground the run had.
#include <Eigen/Geometry>

#include "mesh/triangle_mesh.h"
#include "sim/terrain.h"

namespace blaberus::gltf {

// A flat quad at height z over `area` (x, y), normal up.
mesh::TriangleMesh ground_plane(const Eigen::AlignedBox2d& area, double z);

// The terrain's height() on a grid over `area`, `spacing` apart (coarser when the grid would
// exceed `max_vertices`); normals from the terrain's normal().
mesh::TriangleMesh terrain_mesh(const sim::Terrain& terrain, const Eigen::AlignedBox2d& area, double spacing,
                                std::size_t max_vertices = 250000);

}  // namespace blaberus::gltf
