// The ground: analytic heights and normals of each terrain kind, the heightfield file and its
// errors, and Bullet's shapes agreeing with height() under ray tests.
#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <random>

#include "common/errors.h"
#include "dsl/tree.h"
#include "sim/terrain.h"
#include "test_support.h"

namespace blaberus::sim {
namespace {

namespace fs = std::filesystem;
using dsl::inches;
using dsl::TerrainKind;

constexpr double kIn = 0.0254;
const SourceLoc kWhere{"scenario.yaml", 7, 5};
const fs::path kBadCsv = fs::path(BLABERUS_TEST_DATA) / "bad" / "csv";

Terrain make(const dsl::TerrainConfig& cfg, const fs::path& base = {}) { return Terrain::from_config(cfg, base, kWhere); }

// The Bullet side: the terrain's pieces in a collision world, probed by vertical rays.
class RayProbe {
 public:
  explicit RayProbe(const Terrain& t) : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &config_) {
    for (const auto& p : t.bullet_pieces()) {
      auto o = std::make_unique<btCollisionObject>();
      o->setCollisionShape(p.shape);
      o->setWorldTransform(p.transform);
      world_.addCollisionObject(o.get());
      objects_.push_back(std::move(o));
    }
  }
  ~RayProbe() {
    for (auto& o : objects_) world_.removeCollisionObject(o.get());
  }
  std::optional<double> z(double x, double y) {
    const btVector3 from(x, y, 5.0), to(x, y, -5.0);
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    world_.rayTest(from, to, cb);
    if (!cb.hasHit()) return std::nullopt;
    return cb.m_hitPointWorld.z();
  }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
};

void expect_rays_agree(const Terrain& t, const std::vector<std::pair<double, double>>& points, double tol = 1e-3) {
  RayProbe probe(t);
  for (const auto& [x, y] : points) {
    const auto z = probe.z(x, y);
    ASSERT_TRUE(z.has_value()) << "no ground under (" << x << ", " << y << ") for " << t.describe();
    EXPECT_NEAR(*z, t.height(x, y), tol) << "at (" << x << ", " << y << ") for " << t.describe();
  }
}

// Finite differences of height(): normal() must be the normal of that very surface.
void expect_normal_matches_height(const Terrain& t, double x, double y) {
  const double e = 1e-6;
  const double gx = (t.height(x + e, y) - t.height(x - e, y)) / (2 * e);
  const double gy = (t.height(x, y + e) - t.height(x, y - e)) / (2 * e);
  const Eigen::Vector3d want = Eigen::Vector3d(-gx, -gy, 1).normalized();
  const Eigen::Vector3d n = t.normal(x, y);
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  EXPECT_NEAR((n - want).norm(), 0.0, 1e-6) << "at (" << x << ", " << y << ")";
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = test::fresh_temp_dir("terrain");
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(Terrain, FlatIsOneLevelEverywhere) {
  dsl::TerrainConfig c;
  c.height = inches(1.5);
  const Terrain t = make(c);
  for (double x : {-100.0, 0.0, 3.0})
    for (double y : {-50.0, 0.0, 0.7}) {
      EXPECT_DOUBLE_EQ(t.height(x, y), 1.5 * kIn);
      EXPECT_EQ(t.normal(x, y), Eigen::Vector3d::UnitZ());
    }
  EXPECT_EQ(t.describe(), "flat at z = 1.5 in");
  EXPECT_EQ(t.bullet_pieces().size(), 1u);
  expect_rays_agree(t, {{0, 0}, {1.2, -0.7}, {30, 40}});
}

TEST(Terrain, StepRaisesABlockAcrossTheExtent) {
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Step;
  c.height = inches(-0.5);
  c.step_x = inches(12);
  c.step_height = inches(2);
  c.step_length = inches(10);
  c.extent = inches(100);
  const Terrain t = make(c);
  EXPECT_DOUBLE_EQ(t.height(11.9 * kIn, 0), -0.5 * kIn);
  EXPECT_DOUBLE_EQ(t.height(12.1 * kIn, 0), 1.5 * kIn);
  EXPECT_DOUBLE_EQ(t.height(21.9 * kIn, 49 * kIn), 1.5 * kIn);
  EXPECT_DOUBLE_EQ(t.height(22.1 * kIn, 0), -0.5 * kIn);   // past its far end
  EXPECT_DOUBLE_EQ(t.height(15 * kIn, 51 * kIn), -0.5 * kIn);  // beside it, beyond the extent
  EXPECT_EQ(t.normal(15 * kIn, 0), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(t.bullet_pieces().size(), 2u);
  EXPECT_EQ(t.lowest(), -0.5 * kIn);
  expect_rays_agree(t, {{0, 0}, {11.5 * kIn, 3 * kIn}, {12.5 * kIn, 0}, {17 * kIn, -40 * kIn}, {21.5 * kIn, 49 * kIn},
                        {22.5 * kIn, 0}, {15 * kIn, 55 * kIn}});
}

TEST(Terrain, WavyFollowsTheSeedsProfile) {
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Wavy;
  c.height = inches(1);
  c.amplitude = inches(0.5);
  c.wavelength = inches(24);
  c.extent = inches(120);
  const Terrain t = make(c);
  EXPECT_NEAR(t.height(6 * kIn, 0), 1.5 * kIn, 1e-12);     // a crest: a quarter wave
  EXPECT_NEAR(t.height(18 * kIn, 33 * kIn), 0.5 * kIn, 1e-12);  // a trough, any y
  EXPECT_NEAR(t.height(0, 0), 1 * kIn, 1e-12);
  EXPECT_NEAR(t.height(70 * kIn, 0), 0.5 * kIn, 1e-12);    // beyond the extent: the lowest level
  // At x = 0 the slope is a * 2 pi / wavelength.
  const double slope = 0.5 * 2 * std::numbers::pi / 24;
  EXPECT_NEAR((t.normal(0, 0) - Eigen::Vector3d(-slope, 0, 1).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t.normal(6 * kIn, 0) - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  for (double x : {0.013, 0.1, -0.37}) expect_normal_matches_height(t, x, 0.2);
  // Bullet samples the waves finely enough to stay within 0.1 mm of the profile.
  std::vector<std::pair<double, double>> pts{{70 * kIn, 0}, {-61 * kIn, 10 * kIn}};
  for (double x = -1.4; x < 1.4; x += 0.0737) pts.emplace_back(x, 0.31 * x - 0.2);
  expect_rays_agree(t, pts, 1e-4);
}

TEST(Terrain, WavyInTwoDirections) {
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Wavy;
  c.amplitude = inches(1);
  c.wavelength = inches(20);
  c.wavelength_y = inches(30);
  c.extent = inches(60);
  const Terrain t = make(c);
  EXPECT_NEAR(t.height(5 * kIn, 0), 1 * kIn, 1e-12);
  EXPECT_NEAR(t.height(5 * kIn, 15 * kIn), -1 * kIn, 1e-12);  // cos(pi) turns the crest over
  EXPECT_NEAR(t.height(5 * kIn, 7.5 * kIn), 0, 1e-12);
  for (double y : {0.05, -0.21, 0.33}) expect_normal_matches_height(t, 0.07, y);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-29 * kIn, 29 * kIn);
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < 60; ++i) pts.emplace_back(u(rng), u(rng));
  expect_rays_agree(t, pts, 1e-4);
}

TEST(Terrain, WavesTooFineForBulletAreRefused) {
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Wavy;
  c.amplitude = inches(12);
  c.wavelength = inches(2);
  c.extent = inches(1000);
  try {
    (void)make(c);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).key_path, "dynamics.terrain.wavelength");
    EXPECT_EQ(e.diagnostics().at(0).loc.line, 7);
  }
}

// A 4 x 3 grid in mm, 50 mm apart, its corner at (0.1, 0.2) m.
const char* kSmallGrid =
    "# unit: mm\n"
    "# rows are y, columns x\n"
    "0, 10, 20, 30\n"
    "5, 15, 40, 35\n"
    "\n"
    "-10, 0, +25, 30\r\n";

Terrain small_grid() {
  const fs::path f = write_file("small.csv", kSmallGrid);
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Heightfield;
  c.file = f.filename().string();
  c.spacing = {0.05};
  c.origin_x = {0.1};
  c.origin_y = {0.2};
  return make(c, f.parent_path());
}

TEST(Terrain, HeightfieldIsBilinearBetweenSamples) {
  const Terrain t = small_grid();
  ASSERT_EQ(t.grid().nx, 4);
  ASSERT_EQ(t.grid().ny, 3);
  EXPECT_NEAR(t.height(0.1, 0.2), 0.0, 1e-12);
  EXPECT_NEAR(t.height(0.2, 0.25), 0.040, 1e-12);   // column 2, row 1
  EXPECT_NEAR(t.height(0.25, 0.3), 0.030, 1e-12);   // the far corner
  EXPECT_NEAR(t.height(0.125, 0.225), (0 + 10 + 5 + 15) / 4.0 * 1e-3, 1e-12);  // a cell's middle
  // A quarter into the cell x = 0.15..0.2, y = 0.25..0.3 from its lower corner:
  const double fu = 0.25, fv = 0.75;
  const double want = ((1 - fu) * (1 - fv) * 15 + fu * (1 - fv) * 40 + (1 - fu) * fv * 0 + fu * fv * 25) * 1e-3;
  EXPECT_NEAR(t.height(0.15 + fu * 0.05, 0.25 + fv * 0.05), want, 1e-12);
  // Outside the grid: the lowest sample.
  EXPECT_NEAR(t.lowest(), -0.010, 1e-12);
  EXPECT_NEAR(t.height(0.09, 0.25), -0.010, 1e-12);
  EXPECT_NEAR(t.height(0.2, 0.31), -0.010, 1e-12);
  EXPECT_NEAR(t.height(std::nan(""), 0.25), -0.010, 1e-12);
  EXPECT_EQ(t.normal(0.5, 0.5), Eigen::Vector3d::UnitZ());
  for (auto [x, y] : {std::pair{0.12, 0.21}, {0.17, 0.27}, {0.23, 0.28}}) expect_normal_matches_height(t, x, y);
  EXPECT_NE(t.describe().find("heightfield small.csv: 4 x 3 heights"), std::string::npos) << t.describe();
}

TEST(Terrain, HeightfieldShapeSitsWhereTheSamplesAre) {
  // Bullet centres a heightfield on its AABB; on the samples and along the grid lines its
  // triangles meet the bilinear surface exactly, so these points pin the placement down.
  const Terrain t = small_grid();
  std::vector<std::pair<double, double>> pts;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const double x = 0.1 + 0.05 * i, y = 0.2 + 0.05 * j;
      pts.emplace_back(x + 1e-4, y + 1e-4 * (j == 2 ? -1 : 1));
      if (i < 3) pts.emplace_back(x + 0.0173, y + (j == 2 ? -1e-5 : 1e-5));  // along a row
      if (j < 2) pts.emplace_back(x + (i == 3 ? -1e-5 : 1e-5), y + 0.031);   // along a column
    }
  pts.emplace_back(0.0, 0.0);  // off the grid: the plane at the lowest level
  pts.emplace_back(0.4, 0.25);
  expect_rays_agree(t, pts, 1e-4);
}

TEST(Terrain, ShippedBumpsLoadAndBulletAgrees) {
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Heightfield;
  c.file = "data/terrain_bumps.csv";
  c.origin_x = inches(-20);
  c.origin_y = inches(-20);
  const Terrain t = make(c, test::source_dir() / "scenarios");
  EXPECT_EQ(t.grid().nx, 41);
  EXPECT_EQ(t.grid().ny, 41);
  double top = -1;
  for (double z : t.grid().z) top = std::max(top, z);
  EXPECT_GT(top, 0.3 * kIn);
  EXPECT_LT(top, 0.5 * kIn);
  EXPECT_LT(t.lowest(), -0.1 * kIn);
  // Inside cells the triangles and the bilinear surface part by a fraction of a millimetre on
  // these gentle bumps.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-19.9 * kIn, 19.9 * kIn);
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(u(rng), u(rng));
  expect_rays_agree(t, pts, 1e-3);
}

TEST(Terrain, MovingKeepsTheShapesValid) {
  Terrain a = small_grid();
  const double z = a.height(0.2, 0.25);
  Terrain b = std::move(a);
  expect_rays_agree(b, {{0.2 + 1e-4, 0.25 + 1e-4}});
  Terrain c = make(dsl::TerrainConfig{});
  c = std::move(b);
  EXPECT_DOUBLE_EQ(c.height(0.2, 0.25), z);
  expect_rays_agree(c, {{0.2 + 1e-4, 0.25 + 1e-4}, {0.13, 0.21}});
}

TEST(Terrain, MissingOrUnnamedFileIsAnInputErrorAtTheScenarioKey) {
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Heightfield;
  for (const std::string file : {"", "no_such_heights.csv"}) {
    c.file = file;
    try {
      (void)make(c, BLABERUS_TEST_DATA);
      FAIL() << "expected InputError for '" << file << "'";
    } catch (const InputError& e) {
      const Diagnostic& d = e.diagnostics().at(0);
      EXPECT_EQ(d.loc.file, "scenario.yaml");
      EXPECT_EQ(d.loc.line, 7);
      EXPECT_EQ(d.key_path, "dynamics.terrain.file");
      if (!file.empty()) {
        EXPECT_NE(d.message.find("'no_such_heights.csv' not found"), std::string::npos) << d.message;
        EXPECT_NE(d.hint.find(BLABERUS_TEST_DATA), std::string::npos) << d.hint;
      }
    }
  }
}

struct BadCsv {
  const char* file;
  int line, column;  // column 0: none given
  const char* expect;
};

TEST(Terrain, MalformedHeightfieldFilesNameFileLineAndProblem) {
  const std::vector<BadCsv> cases = {
      {"heightfield_ragged.csv", 4, 8, "this row has 3 heights, the first row (line 2) has 4"},
      {"heightfield_not_a_number.csv", 5, 7, "'O.5' is not a number"},
      {"heightfield_empty.csv", 1, 0, "the heightfield file is empty"},
      {"heightfield_nan.csv", 3, 3, "'nan' is not a finite height"},
      {"heightfield_no_unit.csv", 1, 1, "no unit line before the heights"},
      {"heightfield_angle_unit.csv", 1, 1, "'deg' is a unit of angle; heights need a length unit"},
      {"heightfield_one_row.csv", 2, 0, "at least 2 rows and 2 columns of heights, got 1 x 5"},
      {"heightfield_no_rows.csv", 4, 0, "holds no rows of heights"},
      {"heightfield_huge.csv", 3, 5, "height '2e6' is more than 1000 m from zero"},
  };
  for (const auto& bc : cases) {
    dsl::TerrainConfig c;
    c.kind = TerrainKind::Heightfield;
    c.file = bc.file;
    try {
      (void)make(c, kBadCsv);
      ADD_FAILURE() << bc.file << ": expected InputError";
    } catch (const InputError& e) {
      const Diagnostic& d = e.diagnostics().at(0);
      EXPECT_EQ(d.loc.file, (kBadCsv / bc.file).string());
      EXPECT_EQ(d.loc.line, bc.line) << bc.file;
      EXPECT_EQ(d.loc.column, bc.column) << bc.file;
      EXPECT_NE(d.message.find(bc.expect), std::string::npos) << bc.file << ": " << d.message;
      EXPECT_NE(std::string(e.what()).find(bc.file), std::string::npos) << e.what();
    }
  }
}

TEST(Terrain, BadConfigValuesAreRefused) {
  dsl::TerrainConfig c;
  c.kind = TerrainKind::Step;
  c.step_length = inches(0);
  EXPECT_THROW((void)make(c), InputError);
  c = {};
  c.extent = {std::nan("")};
  EXPECT_THROW((void)make(c), InputError);
  c = {};
  c.kind = TerrainKind::Wavy;
  c.wavelength = inches(-3);
  EXPECT_THROW((void)make(c), InputError);
}

TEST(TerrainConfig, ParsesFromTheScenarioLanguageAndDumpsBack) {
  const dsl::Node n = dsl::parse_yaml("kind: heightfield\nfile: data/terrain_bumps.csv\nspacing: 0.5 in\norigin_x: -20 in\n", "s.yaml");
  dsl::ParseContext ctx;
  dsl::TerrainConfig c;
  dsl::read_value(n, c, "dynamics.terrain", ctx, {});
  ASSERT_TRUE(ctx.diags.empty()) << ctx.diags.front().str();
  EXPECT_EQ(c.kind, TerrainKind::Heightfield);
  EXPECT_DOUBLE_EQ(c.spacing.si, 0.5 * kIn);
  EXPECT_DOUBLE_EQ(c.origin_x.si, -20 * kIn);
  EXPECT_DOUBLE_EQ(c.extent.si, 240 * kIn);  // untouched default
  const dsl::Node again = dsl::parse_yaml(dsl::dump_value(c).dump(), "dump");
  dsl::TerrainConfig back;
  dsl::read_value(again, back, "", ctx, {});
  ASSERT_TRUE(ctx.diags.empty()) << ctx.diags.front().str();
  EXPECT_EQ(dsl::dump_value(back), dsl::dump_value(c));
  EXPECT_TRUE(dsl::schema_of<dsl::TerrainConfig>()["properties"].contains("wavelength_y"));

  const dsl::Node bad = dsl::parse_yaml("kind: wavey\namplitude: 30 in\n", "s.yaml");
  dsl::ParseContext bctx;
  dsl::read_value(bad, c, "dynamics.terrain", bctx, {});
  ASSERT_EQ(bctx.diags.size(), 2u);
  EXPECT_EQ(bctx.diags[0].hint, "did you mean 'wavy'?");
  EXPECT_EQ(bctx.diags[1].key_path, "dynamics.terrain.amplitude");
  EXPECT_NE(bctx.diags[1].message.find("above the maximum 24 in"), std::string::npos) << bctx.diags[1].message;
}

}  // namespace
}  // namespace blaberus::sim
