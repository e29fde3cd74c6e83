#include "sim/terrain.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace blaberus::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Largest gap between the wave profile and the triangles Bullet sees; far below what a foot of
// Robot V's size could feel.
constexpr double kWaveTolerance = 1e-4;  // [m]
constexpr double kMaxWaveSample = 0.5 * 0.0254;
constexpr int kMaxWaveSide = 2049;

std::string in(double m) { return fmt::format("{:.4g} in", m / 0.0254 + 0.0); }  // + 0.0: no "-0 in"

}  // namespace

Terrain Terrain::from_config(const dsl::TerrainConfig& cfg, const std::filesystem::path& base_dir, const SourceLoc& where) {
  auto bad = [&](const char* key, const std::string& msg, const std::string& hint = {}) {
    throw InputError(where, std::string("dynamics.terrain.") + key, msg, hint);
  };
  auto positive = [&](const char* key, const dsl::Length& v) {
    if (!(std::isfinite(v.si) && v.si > 0)) bad(key, fmt::format("must be a positive length, got {} m", v.si));
  };
  auto finite = [&](const char* key, const dsl::Length& v) {
    if (!std::isfinite(v.si)) bad(key, "must be a finite length");
  };
  finite("height", cfg.height);
  positive("extent", cfg.extent);

  Terrain t;
  t.cfg_ = cfg;
  const double h = cfg.height.si;
  switch (cfg.kind) {
    case dsl::TerrainKind::Flat:
      t.floor_ = h;
      t.add_plane(h);
      break;
    case dsl::TerrainKind::Step: {
      finite("step_x", cfg.step_x);
      positive("step_length", cfg.step_length);
      if (!(std::isfinite(cfg.step_height.si) && cfg.step_height.si >= 0))
        bad("step_height", "must be zero or a positive length", "a pit is a heightfield");
      t.floor_ = h;
      t.add_plane(h);
      if (cfg.step_height.si > 0) {
        const double l = cfg.step_length.si, w = cfg.extent.si, sh = cfg.step_height.si;
        auto box = std::make_unique<btBoxShape>(btVector3(l / 2, w / 2, sh / 2));
        btTransform tr = btTransform::getIdentity();
        tr.setOrigin(btVector3(cfg.step_x.si + l / 2, 0, h + sh / 2));
        t.pieces_.push_back({box.get(), tr});
        t.shapes_.push_back(std::move(box));
      }
      break;
    }
    case dsl::TerrainKind::Wavy: {
      positive("wavelength", cfg.wavelength);
      if (!(std::isfinite(cfg.wavelength_y.si) && cfg.wavelength_y.si >= 0)) bad("wavelength_y", "must be zero (no waves in y) or a positive length");
      if (!(std::isfinite(cfg.amplitude.si) && cfg.amplitude.si >= 0)) bad("amplitude", "must be zero or a positive length");
      const double a = cfg.amplitude.si, e = cfg.extent.si;
      const double k = kTwoPi / cfg.wavelength.si + (cfg.wavelength_y.si > 0 ? kTwoPi / cfg.wavelength_y.si : 0.0);
      // Linear interpolation of a * sin misses by at most a k^2 s^2 / 8 between samples s apart.
      const double s = a > 0 ? std::min(kMaxWaveSample, std::sqrt(8 * kWaveTolerance / a) / k) : kMaxWaveSample;
      const double nx = std::ceil(e / s) + 1;
      if (nx > kMaxWaveSide)
        bad("wavelength", fmt::format("waves this short and tall need {:.0f} samples across the {} extent for Bullet, more than {}", nx, in(e), kMaxWaveSide),
            "make the extent smaller, the waves longer or the amplitude smaller");
      Grid& g = t.grid_;
      g.nx = static_cast<int>(nx);
      g.ny = cfg.wavelength_y.si > 0 ? g.nx : 2;  // waves along x only: one strip of quads in y
      g.x0 = g.y0 = -e / 2;
      g.dx = e / (g.nx - 1);
      g.dy = e / (g.ny - 1);
      g.z.resize(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          g.z[static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nx) + static_cast<std::size_t>(i)] =
              t.height(std::min(g.x0 + i * g.dx, e / 2), std::min(g.y0 + j * g.dy, e / 2));  // min: the far edge stays inside
      t.floor_ = h - a;
      t.add_plane(t.floor_);
      t.add_heightfield();
      break;
    }
    case dsl::TerrainKind::Heightfield: {
      if (cfg.file.empty()) bad("file", "a heightfield terrain needs a file of heights", "e.g. file: data/terrain_bumps.csv");
      positive("spacing", cfg.spacing);
      finite("origin_x", cfg.origin_x);
      finite("origin_y", cfg.origin_y);
      std::filesystem::path p = cfg.file;
      if (p.is_relative()) p = base_dir / p;
      std::error_code ec;
      if (!std::filesystem::is_regular_file(p, ec))
        bad("file", "heightfield file '" + cfg.file + "' not found", "looked for " + p.string() + "; the path is relative to the file that names it");
      t.file_ = p.filename().string();
      t.grid_ = read_heightfield_csv(p);
      t.grid_.x0 = cfg.origin_x.si;
      t.grid_.y0 = cfg.origin_y.si;
      t.grid_.dx = t.grid_.dy = cfg.spacing.si;
      t.floor_ = *std::min_element(t.grid_.z.begin(), t.grid_.z.end());
      t.add_plane(t.floor_);
      t.add_heightfield();
      break;
    }
  }
  return t;
}

void Terrain::add_plane(double z) {
  auto plane = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  btTransform tr = btTransform::getIdentity();
  tr.setOrigin(btVector3(0, 0, z));
  pieces_.push_back({plane.get(), tr});
  shapes_.push_back(std::move(plane));
}

void Terrain::add_heightfield() {
  const auto [lo, hi] = std::minmax_element(grid_.z.begin(), grid_.z.end());
  // A little slack keeps the AABB from being flat when every sample is equal.
  const double zmin = *lo - 1e-3, zmax = *hi + 1e-3;
  auto hf = std::make_unique<btHeightfieldTerrainShape>(grid_.nx, grid_.ny, grid_.z.data(), zmin, zmax, 2, false);
  hf->setLocalScaling(btVector3(grid_.dx, grid_.dy, 1));
  // Bullet centres the shape on its AABB: grid (0, 0) sits at minus half the grid's size, and a
  // sample's height is taken relative to the middle of [zmin, zmax]. Placing the shape at that
  // centre puts every sample back at its world position.
  btTransform tr = btTransform::getIdentity();
  tr.setOrigin(btVector3(grid_.x0 + 0.5 * (grid_.nx - 1) * grid_.dx, grid_.y0 + 0.5 * (grid_.ny - 1) * grid_.dy, 0.5 * (zmin + zmax)));
  pieces_.push_back({hf.get(), tr});
  shapes_.push_back(std::move(hf));
}

bool Terrain::in_extent(double x, double y) const {
  const double e = cfg_.extent.si / 2;
  return std::abs(x) <= e && std::abs(y) <= e;
}

bool Terrain::on_step(double x, double y) const {
  return cfg_.step_height.si > 0 && x >= cfg_.step_x.si && x <= cfg_.step_x.si + cfg_.step_length.si &&
         std::abs(y) <= cfg_.extent.si / 2;
}

bool Terrain::grid_sample(double x, double y, double& z, double& dzdx, double& dzdy) const {
  const double lu = (x - grid_.x0) / grid_.dx, lv = (y - grid_.y0) / grid_.dy;
  // The slack keeps a point on the far edge, such as a sample's own position, from rounding off it.
  constexpr double slack = 1e-9;
  if (!(lu >= -slack && lv >= -slack && lu <= grid_.nx - 1 + slack && lv <= grid_.ny - 1 + slack)) return false;  // also NaN
  const double u = std::clamp(lu, 0.0, grid_.nx - 1.0), v = std::clamp(lv, 0.0, grid_.ny - 1.0);
  const int i = std::min(static_cast<int>(u), grid_.nx - 2), j = std::min(static_cast<int>(v), grid_.ny - 2);
  const double fu = u - i, fv = v - j;
  const double z00 = grid_.at(i, j), z10 = grid_.at(i + 1, j), z01 = grid_.at(i, j + 1), z11 = grid_.at(i + 1, j + 1);
  z = (1 - fu) * (1 - fv) * z00 + fu * (1 - fv) * z10 + (1 - fu) * fv * z01 + fu * fv * z11;
  dzdx = ((1 - fv) * (z10 - z00) + fv * (z11 - z01)) / grid_.dx;
  dzdy = ((1 - fu) * (z01 - z00) + fu * (z11 - z10)) / grid_.dy;
  return true;
}

double Terrain::height(double x, double y) const {
  const double h = cfg_.height.si;
  switch (cfg_.kind) {
    case dsl::TerrainKind::Flat: return h;
    case dsl::TerrainKind::Step: return on_step(x, y) ? h + cfg_.step_height.si : h;
    case dsl::TerrainKind::Wavy: {
      if (!in_extent(x, y)) return floor_;
      const double wy = cfg_.wavelength_y.si > 0 ? std::cos(kTwoPi * y / cfg_.wavelength_y.si) : 1.0;
      return h + cfg_.amplitude.si * std::sin(kTwoPi * x / cfg_.wavelength.si) * wy;
    }
    case dsl::TerrainKind::Heightfield: {
      double z = 0, gx = 0, gy = 0;
      return grid_sample(x, y, z, gx, gy) ? z : floor_;
    }
  }
  return h;
}

Eigen::Vector3d Terrain::normal(double x, double y) const {
  double gx = 0, gy = 0;  // slope of the surface
  if (cfg_.kind == dsl::TerrainKind::Wavy && in_extent(x, y)) {
    const double kx = kTwoPi / cfg_.wavelength.si;
    const double ky = cfg_.wavelength_y.si > 0 ? kTwoPi / cfg_.wavelength_y.si : 0.0;
    const double a = cfg_.amplitude.si;
    gx = a * kx * std::cos(kx * x) * std::cos(ky * y);
    gy = -a * ky * std::sin(kx * x) * std::sin(ky * y);
  } else if (cfg_.kind == dsl::TerrainKind::Heightfield) {
    double z = 0;
    if (!grid_sample(x, y, z, gx, gy)) gx = gy = 0;
  }
  return Eigen::Vector3d(-gx, -gy, 1.0).normalized();
}

std::string Terrain::describe() const {
  const double h = cfg_.height.si;
  switch (cfg_.kind) {
    case dsl::TerrainKind::Flat: return "flat at z = " + in(h);
    case dsl::TerrainKind::Step:
      return fmt::format("step {} high from x = {} to {} (across the {} extent) on ground at z = {}", in(cfg_.step_height.si),
                         in(cfg_.step_x.si), in(cfg_.step_x.si + cfg_.step_length.si), in(cfg_.extent.si), in(h));
    case dsl::TerrainKind::Wavy: {
      std::string s = fmt::format("wavy: z = {} + {} sin(2 pi x / {})", in(h), in(cfg_.amplitude.si), in(cfg_.wavelength.si));
      if (cfg_.wavelength_y.si > 0) s += fmt::format(" cos(2 pi y / {})", in(cfg_.wavelength_y.si));
      return s + fmt::format(" over a {} square, flat at z = {} beyond", in(cfg_.extent.si), in(floor_));
    }
    case dsl::TerrainKind::Heightfield: {
      const double top = *std::max_element(grid_.z.begin(), grid_.z.end());
      return fmt::format("heightfield {}: {} x {} heights {} apart from (x, y) = ({}, {}), z = {} .. {}", file_, grid_.nx, grid_.ny,
                         in(grid_.dx), in(grid_.x0), in(grid_.y0), in(floor_), in(top));
    }
  }
  return "?";
}

}  // namespace blaberus::sim
