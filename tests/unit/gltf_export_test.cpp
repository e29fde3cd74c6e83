// glTF export of a finished run: a short shipped walking run (ground_walking_tripod, 2 s)
// exported by the CLI, read back with tinygltf's loader, and its animation evaluated the way a
// viewer does (linear translation, slerp rotation, node transforms composed from the scene's
// root). At two times between log samples every foot node must sit where forward kinematics of
// the recorded joint angles, placed by the recorded body pose, puts the foot, and the two poses
// must differ. The expected side is computed here from signals.csv, not by the exporter's code.
#include <tiny_gltf.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>

#include "kinematics/forward.h"
#include "record/signal_table.h"
#include "render/robot_pose.h"
#include "render/run_robot.h"
#include "render/scene.h"
#include "test_support.h"

namespace blaberus {
namespace {

// Linear interpolation of a recorded column at run time t.
double recorded(const record::SignalTable& s, const std::string& name, double t) {
  const auto& c = s.column(name);
  const auto& time = s.time();
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  if (it == time.begin()) return c.values.front();
  if (it == time.end()) return c.values.back();
  const auto i = static_cast<std::size_t>(it - time.begin());
  const double a = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return c.values[i - 1] + a * (c.values[i] - c.values[i - 1]);
}

// The expected foot of a leg in the engine's world frame: FK of the recorded angles, body pose
// as the README's signal table defines it (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Vector3d expected_foot(const model::LegModel& leg, const record::SignalTable& s, double t) {
  std::vector<double> q;
  for (const auto& j : leg.joints) q.push_back(recorded(s, "joint." + leg.name + "." + j + ".q", t));
  const Eigen::Vector3d body_point = kinematics::forward_kinematics(leg, q).body_frame[4];
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(recorded(s, "body.yaw", t), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(recorded(s, "body.pitch", t), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(recorded(s, "body.roll", t), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d p(recorded(s, "body.x", t), recorded(s, "body.y", t), recorded(s, "body.z", t));
  return r * body_point + p;
}

// A viewer's reading of a glTF document at animation time tau.
class Player {
 public:
  explicit Player(const tinygltf::Model& doc) : doc_(doc) {
    parent_.assign(doc.nodes.size(), -1);
    for (std::size_t i = 0; i < doc.nodes.size(); ++i)
      for (int c : doc.nodes[i].children) parent_[static_cast<std::size_t>(c)] = static_cast<int>(i);
  }
  int node(const std::string& name) const {
    for (std::size_t i = 0; i < doc_.nodes.size(); ++i)
      if (doc_.nodes[i].name == name) return static_cast<int>(i);
    return -1;
  }
  // glTF's y-up world position of a node's origin.
  Eigen::Vector3d world_origin(int n, double tau) const { return world(n, tau).translation(); }
  Eigen::Affine3d world(int n, double tau) const {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    for (int i = n; i >= 0; i = parent_[static_cast<std::size_t>(i)]) t = local(i, tau) * t;
    return t;
  }
  // A node's mesh vertices placed in the world (glTF frame) at tau.
  std::vector<Eigen::Vector3d> world_vertices(int n, double tau) const {
    const auto& node = doc_.nodes[static_cast<std::size_t>(n)];
    std::vector<Eigen::Vector3d> out;
    if (node.mesh < 0) return out;
    const Eigen::Affine3d w = world(n, tau);
    for (const auto& p : doc_.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      const auto v = floats(p.attributes.at("POSITION"));
      for (std::size_t i = 0; i + 2 < v.size(); i += 3) out.push_back(w * Eigen::Vector3d(v[i], v[i + 1], v[i + 2]));
    }
    return out;
  }
  bool animated(int n, const std::string& path) const {
    for (const auto& c : doc_.animations.at(0).channels)
      if (c.target_node == n && c.target_path == path) return true;
    return false;
  }

 private:
  std::vector<float> floats(int accessor) const {
    const auto& a = doc_.accessors.at(static_cast<std::size_t>(accessor));
    EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
    const auto& v = doc_.bufferViews.at(static_cast<std::size_t>(a.bufferView));
    const auto& b = doc_.buffers.at(static_cast<std::size_t>(v.buffer));
    const int comps = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    std::vector<float> out(a.count * static_cast<std::size_t>(comps));
    std::memcpy(out.data(), b.data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(float));
    return out;
  }
  // Keyframe i and the fraction towards i + 1 at tau (held at the ends).
  std::pair<std::size_t, double> locate(const std::vector<float>& t, double tau) const {
    if (tau <= t.front()) return {0, 0.0};
    if (tau >= t.back()) return {t.size() - 1, 0.0};
    const auto i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), static_cast<float>(tau)) - t.begin()) - 1;
    return {i, (tau - t[i]) / (t[i + 1] - t[i])};
  }
  Eigen::Affine3d local(int n, double tau) const {
    const auto& node = doc_.nodes[static_cast<std::size_t>(n)];
    Eigen::Vector3d tr = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rot = Eigen::Quaterniond::Identity();
    if (node.translation.size() == 3) tr = Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]);
    if (node.rotation.size() == 4) rot = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    EXPECT_TRUE(node.matrix.empty() && node.scale.empty()) << node.name;
    const auto& anim = doc_.animations.at(0);
    for (const auto& c : anim.channels) {
      if (c.target_node != n) continue;
      const auto& s = anim.samplers.at(static_cast<std::size_t>(c.sampler));
      EXPECT_EQ(s.interpolation, "LINEAR");
      const auto t = floats(s.input);
      const auto v = floats(s.output);
      const auto [i, a] = locate(t, tau);
      const std::size_t j = std::min(i + 1, t.size() - 1);
      if (c.target_path == "translation") {
        const Eigen::Vector3d p0(v[3 * i], v[3 * i + 1], v[3 * i + 2]), p1(v[3 * j], v[3 * j + 1], v[3 * j + 2]);
        tr = p0 + a * (p1 - p0);
      } else if (c.target_path == "rotation") {
        const Eigen::Quaterniond q0(v[4 * i + 3], v[4 * i], v[4 * i + 1], v[4 * i + 2]), q1(v[4 * j + 3], v[4 * j], v[4 * j + 1], v[4 * j + 2]);
        rot = q0.normalized().slerp(a, q1.normalized());
      } else {
        ADD_FAILURE() << "unexpected channel path " << c.target_path;
      }
    }
    Eigen::Affine3d out = Eigen::Affine3d::Identity();
    out.translation() = tr;
    out.linear() = rot.toRotationMatrix();
    return out;
  }
  const tinygltf::Model& doc_;
  std::vector<int> parent_;
};

// glTF's y-up back to the engine's z-up: the file's "world" node maps (x, y, z) to (x, z, -y).
Eigen::Vector3d engine_frame(const Eigen::Vector3d& g) { return {g.x(), -g.z(), g.y()}; }

class GltfExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::fresh_temp_dir("gltf");
    const auto run = dir_ / "run";
    const auto r = test::run_cli("run scenarios/ground_walking_tripod.yaml --out '" + run.string() +
                                 "' --set walking.duration=2s --set walking.settle=0.5s --set render=null --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static tinygltf::Model load(const std::filesystem::path& file) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model doc;
    std::string err, warn;
    EXPECT_TRUE(loader.LoadBinaryFromFile(&doc, &err, &warn, file.string())) << err;
    EXPECT_TRUE(err.empty()) << err;
    return doc;
  }
  static inline std::filesystem::path dir_;
};

TEST_F(GltfExport, FeetFollowForwardKinematicsOfTheRecordedAnglesAndTheBodyPose) {
  const auto run = dir_ / "run";
  const auto glb = dir_ / "window.glb";
  // A window that does not start at 0: animation time 0 is run time 0.25 s.
  const auto r = test::run_cli("export gltf '" + run.string() + "' -o '" + glb.string() + "' --from 0.25s --to 1.8s");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto doc = load(glb);
  ASSERT_EQ(doc.animations.size(), 1u);
  EXPECT_TRUE(doc.extensionsUsed.empty());
  EXPECT_TRUE(doc.extensionsRequired.empty());
  const double offset = doc.asset.extras.Get("run_time_at_animation_start_s").GetNumberAsDouble();
  EXPECT_NEAR(offset, 0.25, 1e-12);

  // Signals read here (not through the exporter) and the run's model.
  const auto signals = record::SignalTable::read(run);
  const auto robot = render::load_run_robot(run);
  const auto& m = robot.model;
  const Player play(doc);

  // Every joint of the model is a node with its own rotation channel; the body moves.
  const int body = play.node("body");
  ASSERT_GE(body, 0);
  EXPECT_TRUE(play.animated(body, "translation"));
  EXPECT_TRUE(play.animated(body, "rotation"));
  for (const auto& leg : m.legs)
    for (const auto& j : leg.joints) {
      const int n = play.node(leg.name + "_" + j);
      ASSERT_GE(n, 0) << leg.name << "_" << j;
      EXPECT_TRUE(play.animated(n, "rotation")) << leg.name << "_" << j;
    }

  // Two times between log samples (100 Hz), where the viewer interpolates.
  const std::array<double, 2> times{0.503, 1.377};
  std::array<std::vector<Eigen::Vector3d>, 2> feet;
  for (std::size_t k = 0; k < times.size(); ++k) {
    for (const auto& leg : m.legs) {
      const int foot = play.node(leg.name + "_foot");
      ASSERT_GE(foot, 0) << leg.name;
      const Eigen::Vector3d got = engine_frame(play.world_origin(foot, times[k] - offset));
      const Eigen::Vector3d want = expected_foot(leg, signals, times[k]);
      EXPECT_LT((got - want).norm(), 0.5e-3) << leg.name << " foot at t = " << times[k] << " s: glTF (" << got.transpose() << "), FK ("
                                             << want.transpose() << ")";
      feet[k].push_back(got);
    }
  }
  // The robot walked between the two times: some foot moved by more than 2 cm.
  double moved = 0;
  for (std::size_t l = 0; l < feet[0].size(); ++l) moved = std::max(moved, (feet[1][l] - feet[0][l]).norm());
  EXPECT_GT(moved, 0.02) << "the two poses do not differ";

  // The keyframes are the log's samples inside the window plus its two ends.
  std::size_t inside = 0;
  for (double t : signals.time()) inside += t > 0.25 + 1e-9 && t < 1.8 - 1e-9 ? 1 : 0;
  const auto& input = doc.accessors.at(static_cast<std::size_t>(doc.animations[0].samplers[0].input));
  EXPECT_EQ(input.count, inside + 2);
  EXPECT_NEAR(input.maxValues.at(0), 1.8 - 0.25, 1e-6);
}

// Every segment mesh sits where the renderer draws it at the same moment (render::place_robot of
// the recorded pose): the same world bounding box per segment, mirrored left legs included.
TEST_F(GltfExport, MeshesAreWhereTheRendererDrawsThem) {
  const auto run = dir_ / "run";
  const auto glb = dir_ / "meshes.glb";
  ASSERT_EQ(test::run_cli("export gltf '" + run.string() + "' -o '" + glb.string() + "'").exit_code, 0);
  const auto doc = load(glb);
  const Player play(doc);
  const auto robot = render::load_run_robot(run);
  const auto& m = robot.model;
  const auto signals = record::SignalTable::read(run);
  const auto tl = render::recorded_timeline(m, signals);
  const double t = 1.005;
  const auto placed = render::place_robot(m, robot.meshes, tl.pose(t), 0.0);
  // The renderer's items: the body, then per leg its segments with a mesh, proximal first.
  std::vector<std::string> names{"body"};
  for (std::size_t l = 0; l < m.legs.size(); ++l)
    for (const auto& f : kinematics::segment_frames(m.legs[l], tl.pose(t).q[l]))
      if (robot.meshes.find(m.legs[l].type, f.segment)) names.push_back(m.legs[l].name + "_" + kinematics::segment_name(f.segment));
  ASSERT_EQ(names.size(), placed.items.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int n = play.node(names[i]);
    ASSERT_GE(n, 0) << names[i];
    Eigen::AlignedBox3d want, got;
    for (const auto& v : placed.items[i].mesh->vertices) want.extend(placed.items[i].world * v.cast<double>());
    for (const auto& v : play.world_vertices(n, t)) got.extend(engine_frame(v));
    ASSERT_FALSE(got.isEmpty()) << names[i] << " has no mesh in the file";
    EXPECT_LT((got.min() - want.min()).norm() + (got.max() - want.max()).norm(), 1e-3)
        << names[i] << ": glTF box (" << got.min().transpose() << ") - (" << got.max().transpose() << "), renderer's ("
        << want.min().transpose() << ") - (" << want.max().transpose() << ")";
  }
}

TEST_F(GltfExport, GroundAndFootPathsAreAddedOnRequest) {
  const auto run = dir_ / "run";
  const auto plain = dir_ / "plain.glb", full = dir_ / "full.glb";
  ASSERT_EQ(test::run_cli("export gltf '" + run.string() + "' -o '" + plain.string() + "'").exit_code, 0);
  const auto r = test::run_cli("export gltf '" + run.string() + "' -o '" + full.string() + "' --ground --foot-paths");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto a = load(plain), b = load(full);
  const Player pa(a), pb(b);
  EXPECT_LT(pa.node("ground"), 0);
  EXPECT_LT(pa.node("RF_foot_path"), 0);
  const int ground = pb.node("ground");
  ASSERT_GE(ground, 0);
  const int path = pb.node("RF_foot_path");
  ASSERT_GE(path, 0);
  const auto& prim = b.meshes.at(static_cast<std::size_t>(b.nodes[static_cast<std::size_t>(path)].mesh)).primitives.at(0);
  EXPECT_EQ(prim.mode, TINYGLTF_MODE_LINE_STRIP);
  // One point per log row of the run (2 s at 100 Hz).
  EXPECT_EQ(b.accessors.at(static_cast<std::size_t>(prim.attributes.at("POSITION"))).count, record::SignalTable::read(run).rows());
  // The ground of this scenario is flat at z = 0: the plane's vertices are at glTF y = 0.
  const auto& gp = b.meshes.at(static_cast<std::size_t>(b.nodes[static_cast<std::size_t>(ground)].mesh)).primitives.at(0);
  const auto& pos = b.accessors.at(static_cast<std::size_t>(gp.attributes.at("POSITION")));
  EXPECT_NEAR(pos.minValues.at(2), 0.0, 1e-9);  // z before the world node's turn
  EXPECT_NEAR(pos.maxValues.at(2), 0.0, 1e-9);
}

}  // namespace
}  // namespace blaberus
