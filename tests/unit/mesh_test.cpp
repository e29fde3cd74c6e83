// Meshes: primitives are closed with outward normals, generated segments have the robot's
// lengths, files survive an assimp export/import round trip, the committed meshes are what the
// generator makes today, bad mesh files are errors naming file and segment, and hulls hold.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "common/errors.h"
#include "kinematics/forward.h"
#include "kinematics/segment_frames.h"
#include "mesh/convex_hull.h"
#include "mesh/generate.h"
#include "mesh/mesh_io.h"
#include "mesh/robot_meshes.h"
#include "test_support.h"

namespace blaberus {
namespace {

using kinematics::Segment;
constexpr double kIn = 0.0254;

TEST(MeshPrimitives, VolumesMatchTheirFormulas) {
  EXPECT_NEAR(mesh::box(Eigen::Vector3d(1, 2, 3)).volume(), 48.0, 1e-5);
  // A 20-sided prism holds (20 / 2 pi) sin(2 pi / 20) of the circle's area.
  const double r = 0.5, len = 2.0, facet = 20.0 / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi / 20.0);
  EXPECT_NEAR(mesh::cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, len), r).volume(), facet * std::numbers::pi * r * r * len, 1e-5);
  const double vs = mesh::sphere(1.0, 40, 80).volume();
  EXPECT_NEAR(vs, 4.0 / 3.0 * std::numbers::pi, 0.02);  // positive: outward winding
}

TEST(MeshGenerate, SegmentsSpanTheRobotFileLengths) {
  const auto m = test::robot5();
  for (const auto* leg : mesh::leg_types(m)) {
    const auto femur = mesh::generate_segment(*leg, Segment::Femur);
    // The femur tube runs from its frame origin along l3 (the CF joint knuckle is centred there):
    // its far cap lies |l3| along the segment.
    const Eigen::Vector3d dir = leg->l3.normalized();
    double reach = 0;
    for (const auto& v : femur.vertices) reach = std::max(reach, v.cast<double>().dot(dir));
    EXPECT_NEAR(reach, leg->l3.norm(), 1e-6) << leg->type;
    const auto tibia = mesh::generate_segment(*leg, Segment::Tibia);
    reach = 0;
    for (const auto& v : tibia.vertices) reach = std::max(reach, v.cast<double>().dot(leg->l4.normalized()));
    EXPECT_NEAR(reach, leg->l4.norm(), 1e-6) << leg->type;
    EXPECT_GT(femur.volume(), 0.0);
    EXPECT_EQ(mesh::generate_segment(*leg, Segment::GammaLink).empty(), leg->type != "front");
  }
  const auto body = mesh::generate_body(m).bounds();
  EXPECT_NEAR(body.sizes().x(), m.body_length, 1e-6);
  // Rails inside the BC joints; the mounting blocks reach out to them.
  EXPECT_NEAR(body.max().y(), 5 * kIn + 0.375 * kIn, 1e-6);
}

TEST(MeshGenerate, EveryGeneratedMeshIsAClosedConsistentlyWound2Manifold) {
  // Before the body's cross members reached into its rails, its pieces touched face to face.
  mesh::TriangleMesh touching = mesh::box(Eigen::Vector3d(1, 1, 1));
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translation() = Eigen::Vector3d(2, 0, 0);
  touching.append(mesh::box(Eigen::Vector3d(1, 1, 1)), t);
  EXPECT_NE(mesh::manifold_problems(touching), "") << "the check must see faces that touch";
  mesh::TriangleMesh open = mesh::box(Eigen::Vector3d(1, 1, 1));
  open.triangles.pop_back();
  EXPECT_NE(mesh::manifold_problems(open).find("holes"), std::string::npos);
  for (const char* robot : {"scenarios/robots/robot5.yaml", "scenarios/robots/robot3.yaml"}) {
    dsl::SourceMap sources;
    const auto m = model::compile_model(dsl::load_robot(test::source_dir() / robot, {}, &sources), "", &sources);
    EXPECT_EQ(mesh::manifold_problems(mesh::generate_body(m)), "") << robot << " body";
    for (const auto* leg : mesh::leg_types(m))
      for (auto seg : kinematics::kSegments) {
        const auto g = mesh::generate_segment(*leg, seg);
        if (g.empty()) continue;
        EXPECT_EQ(mesh::manifold_problems(g), "") << robot << " " << leg->type << "." << kinematics::segment_name(seg);
        EXPECT_GT(g.volume(), 0.0) << "outward: " << robot << " " << leg->type << "." << kinematics::segment_name(seg);
      }
  }
  // And the committed files, as a reader gets them.
  for (const auto& f : std::filesystem::directory_iterator(test::source_dir() / "meshes/robot5"))
    if (f.path().extension() == ".stl") {
      const auto back = mesh::load_mesh(f.path(), 0.001, f.path().filename().string());
      if (!back.empty()) EXPECT_EQ(mesh::manifold_problems(back), "") << f.path();
    }
}

TEST(MeshIo, StlAndGltfRoundTripThroughAssimp) {
  const auto m = test::robot5();
  const auto original = mesh::generate_segment(m.leg("RM"), Segment::Tibia);
  const auto dir = test::fresh_temp_dir("mesh-roundtrip");
  std::filesystem::create_directories(dir);
  for (auto fmt : {mesh::MeshFormat::StlBinary, mesh::MeshFormat::Gltf, mesh::MeshFormat::Ply}) {
    const auto f = dir / (std::string("tibia") + mesh::mesh_extension(fmt));
    mesh::save_mesh(original, f, fmt, 0.001);  // millimetres in the file
    const auto back = mesh::load_mesh(f, 0.001, "segment middle.tibia");
    EXPECT_EQ(back.triangles.size(), original.triangles.size()) << f;
    EXPECT_TRUE(back.bounds().min().isApprox(original.bounds().min(), 1e-5)) << f;
    EXPECT_TRUE(back.bounds().max().isApprox(original.bounds().max(), 1e-5)) << f;
    EXPECT_NEAR(back.volume(), original.volume(), 1e-3 * original.volume()) << f;
  }
  // The unit scale: the same file read as inches is 25.4 times larger.
  const auto in = mesh::load_mesh(dir / "tibia.stl", 0.001 * 25.4, "x");
  EXPECT_NEAR(in.bounds().sizes().norm(), 25.4 * original.bounds().sizes().norm(), 1e-4);
  std::filesystem::remove_all(dir);
}

TEST(MeshIo, CommittedMeshesAreWhatTheGeneratorMakes) {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(test::robot5_file(), {}, &sources);
  const auto m = model::compile_model(cfg, "", &sources);
  const auto loaded = mesh::load_robot_meshes(cfg, m, &sources);
  ASSERT_FALSE(loaded.body.file.empty()) << "robot5.yaml names its body mesh";
  EXPECT_TRUE(loaded.body.mesh->bounds().isApprox(mesh::generate_body(m).bounds(), 1e-5));
  int files = 1;
  for (const auto* leg : mesh::leg_types(m))
    for (auto s : kinematics::kSegments) {
      if (!kinematics::has_segment(*leg, s)) continue;
      const auto* sm = loaded.find(leg->type, s);
      ASSERT_NE(sm, nullptr);
      ASSERT_FALSE(sm->file.empty()) << leg->type << "." << kinematics::segment_name(s);
      EXPECT_TRUE(std::filesystem::equivalent(sm->file.parent_path(), test::source_dir() / "meshes/robot5"));
      const auto g = mesh::generate_segment(*leg, s).bounds();
      EXPECT_TRUE(sm->mesh->bounds().min().isApprox(g.min(), 1e-4) || (sm->mesh->bounds().min() - g.min()).norm() < 1e-6)
          << leg->type << "." << kinematics::segment_name(s) << ": regenerate meshes/ (blaberus meshes generate)";
      EXPECT_LT((sm->mesh->bounds().max() - g.max()).norm(), 1e-6);
      ++files;
    }
  EXPECT_EQ(files, 17);
}

TEST(MeshIo, TheCoxaRedesignVariantDrawsItsOwnCoxaAndEveryMeshFitsItsSegment) {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(test::source_dir() / "scenarios/robots/robot5_coxa_lateral.yaml", {}, &sources);
  const auto m = model::compile_model(cfg, "", &sources);
  EXPECT_NEAR(m.leg("RF").coxa_inclination, 0.0, 1e-12);
  EXPECT_NEAR(m.leg("RF").l1.x(), 0.0, 1e-12) << "coxa I along the lateral axis";
  const auto meshes = mesh::load_robot_meshes(cfg, m, &sources);  // refuses a mesh that does not fit
  const auto* coxa = meshes.find("front", Segment::CoxaI);
  ASSERT_NE(coxa, nullptr);
  EXPECT_EQ(coxa->file.parent_path().filename(), "robot5_coxa_lateral");
  const auto g = mesh::generate_segment(m.leg("RF"), Segment::CoxaI).bounds();
  EXPECT_LT((coxa->mesh->bounds().max() - g.max()).norm(), 1e-6) << "regenerate meshes/robot5_coxa_lateral";
  EXPECT_LT((coxa->mesh->bounds().min() - g.min()).norm(), 1e-6);
  EXPECT_EQ(meshes.find("front", Segment::Femur)->file.parent_path().filename(), "robot5") << "the rest is Robot V's";
}

TEST(MeshIo, AMeshMadeForAnotherGeometryIsRefusedAndNullDropsItThroughExtends) {
  // Robot V's inclined coxa mesh on a lateral coxa: refused, naming the key.
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(test::robot5_file(), {dsl::parse_override("robot.legs.front.coxa_inclination=0deg")}, &sources);
  const auto m = model::compile_model(cfg, "", &sources);
  try {
    (void)mesh::load_robot_meshes(cfg, m, &sources);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'robot.meshes.legs.front.coxa_I': the mesh front_coxa_I.stl does not fit this robot's coxa_I"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("coxa_I: null"), std::string::npos) << msg;
  }
  // `coxa_I: null` in an extending file removes the entry: the generated coxa of this geometry.
  const auto dir = test::fresh_temp_dir("mesh-null");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "lateral.yaml") << "schema_version: 1\nextends: " << test::robot5_file().string()
                                      << "\nlegs: {front: {coxa_inclination: 0 deg}}\nmeshes: {legs: {front: {coxa_I: null}}}\n";
  dsl::SourceMap s2;
  const auto c2 = dsl::load_robot(dir / "lateral.yaml", {}, &s2);
  const auto m2 = model::compile_model(c2, "", &s2);
  const auto meshes = mesh::load_robot_meshes(c2, m2, &s2);
  EXPECT_TRUE(meshes.find("front", Segment::CoxaI)->file.empty()) << "drawn with the generated mesh";
  EXPECT_FALSE(meshes.find("front", Segment::Femur)->file.empty());
  std::filesystem::remove_all(dir);
}

// A robot file extending robot5 with one mesh entry for the front femur.
std::filesystem::path robot_with_femur_mesh(const std::filesystem::path& dir, const std::string& entry) {
  std::filesystem::create_directories(dir);
  const auto f = dir / "robot.yaml";
  std::ofstream(f) << "extends: " << test::robot5_file().string() << "\nmeshes:\n  legs:\n    front:\n      femur: " << entry << "\n";
  return f;
}

std::string load_error(const std::filesystem::path& robot_file) {
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(robot_file, {}, &sources);
  const auto m = model::compile_model(cfg, "", &sources);
  try {
    (void)mesh::load_robot_meshes(cfg, m, &sources);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshErrors, MissingEmptyAndUnreadableFilesNameFileAndSegment) {
  const auto dir = test::fresh_temp_dir("mesh-errors");
  auto err = load_error(robot_with_femur_mesh(dir, "{file: nowhere.stl}"));
  EXPECT_NE(err.find("nowhere.stl"), std::string::npos) << err;
  EXPECT_NE(err.find("front.femur"), std::string::npos) << err;
  EXPECT_NE(err.find("does not exist"), std::string::npos) << err;

  std::ofstream(dir / "empty.stl").close();
  err = load_error(robot_with_femur_mesh(dir, "{file: empty.stl}"));
  EXPECT_NE(err.find("empty.stl"), std::string::npos) << err;
  EXPECT_NE(err.find("is empty"), std::string::npos) << err;

  std::ofstream(dir / "garbage.obj") << "this is not a mesh\n\x01\x02\x03 at all\n";
  err = load_error(robot_with_femur_mesh(dir, "{file: garbage.obj}"));
  EXPECT_NE(err.find("garbage.obj"), std::string::npos) << err;
  EXPECT_NE(err.find("front.femur"), std::string::npos) << err;

  std::ofstream(dir / "junk.stl") << "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n";
  err = load_error(robot_with_femur_mesh(dir, "{file: junk.stl}"));
  EXPECT_NE(err.find("junk.stl"), std::string::npos) << err;

  std::ofstream(dir / "robot2.yaml") << "extends: " << test::robot5_file().string() << "\nmeshes:\n  legs:\n    front:\n      femr: {file: x.stl}\n";
  err = load_error(dir / "robot2.yaml");
  EXPECT_NE(err.find("unknown segment 'femr'"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

TEST(MeshConfig, OffsetUnitAndColourApply) {
  const auto dir = test::fresh_temp_dir("mesh-offset");
  std::filesystem::create_directories(dir);
  // A 2 x 2 x 2 in cube written in inches, placed over the femur's far joint (4.71, -3.49, 0) in.
  mesh::save_mesh(mesh::box(Eigen::Vector3d::Constant(kIn)), dir / "cube.stl", mesh::MeshFormat::StlBinary, kIn);
  const auto f = robot_with_femur_mesh(dir, "{file: cube.stl, unit: 1 in, offset: {translation: [4.7 in, -3.5 in, 0 in], rotation: [0 deg, 0 deg, 90 deg]}, colour: [1, 0, 0]}");
  dsl::SourceMap sources;
  const auto cfg = dsl::load_robot(f, {}, &sources);
  const auto m = model::compile_model(cfg, "", &sources);
  const auto meshes = mesh::load_robot_meshes(cfg, m, &sources);
  const auto* s = meshes.find("front", Segment::Femur);
  ASSERT_NE(s, nullptr);
  EXPECT_NEAR(s->mesh->bounds().sizes().x(), 2 * kIn, 1e-6);
  EXPECT_TRUE((s->offset * Eigen::Vector3d(kIn, 0, 0)).isApprox(Eigen::Vector3d(4.7 * kIn, -2.5 * kIn, 0), 1e-9));
  EXPECT_EQ(s->colour[0], 1.0f);
  EXPECT_EQ(s->colour[1], 0.0f);
  // The other entries still come from robot5.yaml (mesh entries merge key by key).
  EXPECT_EQ(meshes.find("front", Segment::Tibia)->file.filename(), "front_tibia.stl");
  std::filesystem::remove_all(dir);
}

TEST(ConvexHull, BoxHullIsItsEightCorners) {
  const auto b = mesh::box(Eigen::Vector3d(1, 2, 3));
  const auto h = mesh::convex_hull(b);
  EXPECT_EQ(h.vertices.size(), 8u);
  EXPECT_NEAR(h.surface.volume(), 48.0, 1e-4);
}

TEST(ConvexHull, SimplifiedHullIsSmallAndInsideTheExactOne) {
  const auto m = test::robot5();
  const auto foot = mesh::generate_segment(m.leg("RF"), Segment::Foot);
  const auto exact = mesh::convex_hull(foot);
  const auto simple = mesh::simplified_hull(foot, 42);
  EXPECT_GT(exact.vertices.size(), 42u);
  EXPECT_LE(simple.vertices.size(), 42u);
  const double r = 0.4 * kIn;
  for (const auto& v : simple.vertices) EXPECT_NEAR(v.norm(), r, 1e-3 * r);  // points of the sphere mesh (Bullet works in float)
  EXPECT_LT(simple.surface.volume(), exact.surface.volume() + 1e-12);
  EXPECT_GT(simple.surface.volume(), 0.7 * exact.surface.volume());
  // A segment tube: the simplified hull keeps the tube's length.
  const auto femur = mesh::generate_segment(m.leg("RF"), Segment::Femur);
  const auto fh = mesh::simplified_hull(femur, 42);
  Eigen::AlignedBox3d hb;
  for (const auto& v : fh.vertices) hb.extend(v);
  EXPECT_NEAR(hb.sizes().x(), femur.bounds().sizes().x(), 0.05 * femur.bounds().sizes().x());
}

TEST(SegmentFrames, OriginsAreTheForwardKinematicsPointsAndLeftIsTheMirror) {
  const auto m = test::robot5();
  for (const auto& leg : m.legs) {
    std::vector<double> q;
    for (const auto& r : leg.rom) q.push_back(r.min + 0.3 * (r.max - r.min));
    const auto pose = kinematics::forward_kinematics(leg, q);
    const auto frames = kinematics::segment_frames(leg, q);
    std::map<Segment, Eigen::Vector3d> at;
    for (const auto& f : frames) at[f.segment] = f.body_from_segment.translation();
    EXPECT_TRUE(at[Segment::CoxaI].isApprox(pose.body_frame[0], 1e-12)) << leg.name;
    EXPECT_TRUE(at[Segment::CoxaII].isApprox(pose.body_frame[1], 1e-12)) << leg.name;
    EXPECT_TRUE(at[Segment::Femur].isApprox(pose.body_frame[2], 1e-12)) << leg.name;
    EXPECT_TRUE(at[Segment::Tibia].isApprox(pose.body_frame[3], 1e-12)) << leg.name;
    EXPECT_TRUE(at[Segment::Foot].isApprox(pose.body_frame[4], 1e-12)) << leg.name;
    for (const auto& f : frames) {
      // The tibia runs along l4 in its frame: frame * l4 is the foot.
      if (f.segment == Segment::Tibia) {
        EXPECT_TRUE((f.body_from_segment * leg.l4).isApprox(pose.body_frame[4], 1e-12));
      }
      EXPECT_NEAR(f.body_from_segment.linear().determinant(), leg.side == model::Side::Left ? -1.0 : 1.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace blaberus
