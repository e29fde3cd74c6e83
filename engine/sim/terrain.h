#pragma once
// The ground a dynamic plant walks on, in two forms that must agree: an analytic height and
// normal for the seed's spring-damper feet (sim/foot_ground_contact.h), and Bullet collision
// shapes for Bullet's own contacts. World frame: z up, SI.
//
// The step or the waves fill a square of side `extent` around the origin, a heightfield its
// grid; beyond them the ground is a plane at the lowest level, so a robot that walks off the
// feature does not fall into a void (the seed's feet lost the ground outside its "range of
// ground space", which only ever ended a run).
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <LinearMath/btTransform.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/errors.h"
#include "dsl/terrain_config.h"

namespace blaberus::sim {

class Terrain {
 public:
  // Throws InputError for a bad config (at `where`, key "dynamics.terrain.<key>") or a bad
  // heightfield file (at the CSV's file:line:column, saying what is wrong). Relative `file`
  // paths are taken from `base_dir`.
  static Terrain from_config(const dsl::TerrainConfig& cfg, const std::filesystem::path& base_dir, const SourceLoc& where);

  Terrain(Terrain&&) noexcept = default;
  Terrain& operator=(Terrain&&) noexcept = default;
  Terrain(const Terrain&) = delete;
  Terrain& operator=(const Terrain&) = delete;
  ~Terrain() = default;

  // [m] world z of the ground under (x, y). Wavy ground is the exact profile; a heightfield is
  // bilinear between its samples. On a step's edge the block wins.
  double height(double x, double y) const;
  // Unit, upward: the surface normal of height() (up on the flat parts of a step, including
  // its vertical faces, which have no upward normal).
  Eigen::Vector3d normal(double x, double y) const;
  double lowest() const { return floor_; }  // [m] the level beyond the feature

  // Static Bullet shapes of the ground, each with its world transform. The shapes (and the
  // height samples a heightfield shape reads) live as long as this Terrain, also across moves.
  struct Piece {
    btCollisionShape* shape;
    btTransform transform;
  };
  const std::vector<Piece>& bullet_pieces() const { return pieces_; }

  std::string describe() const;  // "flat at z = 0 in", for reports

  // Height samples on a regular grid, row-major with rows along y (z[j * nx + i] at
  // x0 + i dx, y0 + j dy): a heightfield's data, or the waves as Bullet sees them.
  struct Grid {
    int nx = 0, ny = 0;
    double x0 = 0, y0 = 0, dx = 1, dy = 1;
    std::vector<double> z;
    double at(int i, int j) const { return z[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)]; }
  };
  const Grid& grid() const { return grid_; }

 private:
  Terrain() = default;
  void add_plane(double z);
  void add_heightfield();
  bool on_step(double x, double y) const;
  bool in_extent(double x, double y) const;
  // Bilinear grid height and its slope at (x, y); false outside the grid.
  bool grid_sample(double x, double y, double& z, double& dzdx, double& dzdy) const;

  dsl::TerrainConfig cfg_;
  std::string file_;  // the heightfield file as resolved, for describe()
  Grid grid_;
  double floor_ = 0;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<Piece> pieces_;
};

// Reads a heightfield CSV: a line '# unit: <length unit>' before the data, then one row of
// comma-separated heights per y (the first row at y0), one column per x. Other lines starting
// with '#' and blank lines are skipped. Throws InputError at the file's line and column.
Terrain::Grid read_heightfield_csv(const std::filesystem::path& file);

}  // namespace blaberus::sim
