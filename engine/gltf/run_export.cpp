#include "gltf/run_export.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "common/errors.h"
#include "common/version.h"
#include "gltf/glb_builder.h"
#include "gltf/ground_mesh.h"
#include "gltf/robot_rig.h"
#include "record/signal_scheme.h"
#include "render/scene.h"
#include "sim/terrain.h"

namespace blaberus::gltf {
namespace {

using kinematics::Segment;

SourceLoc at_file(const record::SignalTable& s) { return SourceLoc{s.source().string(), 0, 0}; }

// Every joint of the model must be recorded: a joint held at 0 would be a pose the run never had.
void require_joint_angles(const model::Model& m, const record::SignalTable& s) {
  const auto missing = missing_joint_angles(m, s);
  if (missing.empty()) return;
  throw InputError(at_file(s), "", fmt::format("the run records no {} ({} of the model's {} joint angles missing)", missing.front(),
                                               missing.size(), m.joint_count()),
                   "an exported run records joint.<LEG>.<joint>.q in rad for every joint (a walking run does)");
}

// The exported window and its sample times: the log's rows inside it, and its ends.
std::vector<double> sample_times(const record::SignalTable& s, const render::Timeline& tl, const ExportOptions& o, double& start,
                                 double& end) {
  start = o.from.value_or(tl.start);
  end = o.to.value_or(tl.end);
  auto outside = [&](double t) { return t < tl.start - 1e-9 || t > tl.end + 1e-9; };
  if (o.from && outside(start))
    throw InputError(SourceLoc{"--from", 0, 0}, "--from", fmt::format("time {:g} s is outside the run ({:g} s to {:g} s)", start, tl.start, tl.end), "");
  if (o.to && outside(end))
    throw InputError(SourceLoc{"--to", 0, 0}, "--to", fmt::format("time {:g} s is outside the run ({:g} s to {:g} s)", end, tl.start, tl.end), "");
  if (!(end > start))
    throw InputError(SourceLoc{o.to ? "--to" : "--from", 0, 0}, "",
                     fmt::format("the window {:g} s to {:g} s is empty: --to must be after --from", start, end), "");
  const double gap = o.max_rate && *o.max_rate > 0 ? 1 / *o.max_rate : 0.0;
  std::vector<double> t{start};
  for (double r : s.time())
    if (r > start + 1e-9 && r < end - 1e-9 && r - t.back() >= gap - 1e-9 && end - r >= 0.5 * gap) t.push_back(r);
  t.push_back(end);
  return t;
}

// A segment mesh in its rig node's frame: offset applied, mirrored for a left leg.
mesh::TriangleMesh placed_mesh(const mesh::TriangleMesh& src, const Eigen::Affine3d& t) {
  mesh::TriangleMesh m;
  m.triangles = src.triangles;
  const Eigen::Matrix3d lin = t.linear();
  for (const auto& v : src.vertices) m.vertices.push_back((t * v.cast<double>()).cast<float>());
  for (const auto& n : src.normals) m.normals.push_back((lin * n.cast<double>()).normalized().cast<float>());
  if (lin.determinant() < 0)
    for (auto& tri : m.triangles) std::swap(tri[1], tri[2]);  // a mirror turns the winding round
  return m;
}

Eigen::Vector4f xyzw(const Eigen::Quaterniond& q) { return Eigen::Vector4f(float(q.x()), float(q.y()), float(q.z()), float(q.w())); }
std::vector<double> xyzw_d(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
std::vector<double> xyz_d(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Keyframe quaternions on one hemisphere, so a viewer's slerp takes the short way between them.
void continuous(std::vector<Eigen::Vector4f>& q) {
  for (std::size_t i = 1; i < q.size(); ++i)
    if (q[i].dot(q[i - 1]) < 0) q[i] = -q[i];
}

struct Ground {
  mesh::TriangleMesh mesh;
  std::string what;
};

Ground make_ground(const render::RunRobot& run, const Eigen::AlignedBox2d& area) {
  const auto& sc = run.loaded.scenario;
  if (sc.backend != dsl::BackendKind::Bullet) return {ground_plane(area, 0.0), "a ground plane at z = 0"};
  const auto& tc = sc.dynamics.terrain;
  const auto terrain = sim::Terrain::from_config(tc, dsl::path_from_key(run.loaded, "dynamics.terrain.file", ".").parent_path(),
                                                 dsl::source_of(run.loaded, "dynamics.terrain"));
  if (tc.kind == dsl::TerrainKind::Flat) return {ground_plane(area, terrain.height(0, 0)), "the run's ground: " + terrain.describe()};
  return {terrain_mesh(terrain, area, 0.0127), "the run's terrain: " + terrain.describe()};
}

}  // namespace

std::vector<std::string> missing_joint_angles(const model::Model& m, const record::SignalTable& s) {
  std::vector<std::string> missing;
  for (const auto& leg : m.legs)
    for (const auto& j : leg.joints)
      if (!s.find(record::joint_signal(leg.name + "." + j, "q"))) missing.push_back(record::joint_signal(leg.name + "." + j, "q"));
  return missing;
}

std::string export_run_glb(const render::RunRobot& run, const record::SignalTable& signals, const ExportOptions& opt,
                           ExportSummary* summary) {
  const auto& m = run.model;
  const auto tl = render::recorded_timeline(m, signals);  // the renderer's reading of the signals
  require_joint_angles(m, signals);
  double start = 0, end = 0;
  const auto times = sample_times(signals, tl, opt, start, end);

  // Where the body is at time t, as the renderer draws it (a run without body.z rests on the ground).
  auto body_at = [&](const render::RobotPose& p) {
    return p.rest_on_ground ? render::place_robot(m, run.meshes, p, 0.0).body : p.body;
  };

  const Rig rig = build_rig(m);
  GlbBuilder b;
  auto& doc = b.doc();
  doc.asset.generator = fmt::format("blaberus {} ({})", kEngineVersion, kGitHash);

  // Nodes: the rig in its order (index i is glTF node i), then world, ground and foot paths.
  std::map<std::tuple<std::string, int, int>, int> mesh_of;  // (leg type, side, segment) -> mesh
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < rig.nodes.size(); ++i) {
    const auto& rn = rig.nodes[i];
    tinygltf::Node n;
    n.name = rn.name;
    if (rn.translation.squaredNorm() > 0) n.translation = xyz_d(rn.translation);
    if (rn.joint < 0 && !rn.rotation.isApprox(Eigen::Quaterniond::Identity())) n.rotation = xyzw_d(rn.rotation.normalized());
    const mesh::SegmentMesh* sm = nullptr;
    Eigen::Affine3d to_node = Eigen::Affine3d::Identity();
    std::tuple<std::string, int, int> key{"body", 0, -1};
    if (i == 0) {
      sm = &run.meshes.body;
      to_node = sm->offset;
    } else if (rn.segment) {
      const auto& leg = m.legs[static_cast<std::size_t>(rn.leg)];
      sm = run.meshes.find(leg.type, *rn.segment);
      if (sm) to_node = mesh_to_rig_segment(leg, sm->offset);
      key = {leg.type, static_cast<int>(leg.side), static_cast<int>(*rn.segment)};
    }
    if (sm && sm->mesh && !sm->mesh->empty()) {
      auto it = mesh_of.find(key);
      if (it == mesh_of.end()) {
        const std::string name = i == 0 ? "body" : fmt::format("{}_{}_{}", std::get<0>(key), std::get<1>(key) ? "left" : "right",
                                                               kinematics::segment_name(*rn.segment));
        it = mesh_of.emplace(key, b.triangles(name, placed_mesh(*sm->mesh, to_node), b.material(sm->colour))).first;
      }
      n.mesh = it->second;
      triangles += sm->mesh->triangles.size();
    }
    b.node(std::move(n));
    if (rn.parent >= 0) doc.nodes[static_cast<std::size_t>(rn.parent)].children.push_back(static_cast<int>(i));
  }
  tinygltf::Node world;
  world.name = "world";
  world.rotation = xyzw_d(Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX())));  // z up -> y up
  world.children.push_back(0);

  // The animation: every joint node's rotation, the body's translation and rotation.
  std::vector<std::vector<Eigen::Vector4f>> rot(rig.nodes.size());
  std::vector<Eigen::Vector3f> body_t;
  std::vector<Eigen::Isometry3d> body_pose;
  for (double t : times) {
    const auto pose = tl.pose(t);
    const Eigen::Isometry3d body = body_at(pose);
    body_pose.push_back(body);
    body_t.push_back(body.translation().cast<float>());
    rot[0].push_back(xyzw(Eigen::Quaterniond(body.rotation()).normalized()));
    for (std::size_t i = 1; i < rig.nodes.size(); ++i) {
      const auto& rn = rig.nodes[i];
      if (rn.joint >= 0)
        rot[i].push_back(xyzw(joint_rotation(m, rn, pose.q[static_cast<std::size_t>(rn.leg)][static_cast<std::size_t>(rn.joint)])));
    }
  }
  std::vector<float> anim_t;
  for (double t : times) anim_t.push_back(static_cast<float>(t - start));
  tinygltf::Animation anim;
  anim.name = "run";
  const int input = b.times(anim_t);
  auto channel = [&](int node, const char* path, int output) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(anim.samplers.size()) - 1;
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  };
  channel(0, "translation", b.vec3(body_t, false, false));
  for (std::size_t i = 0; i < rig.nodes.size(); ++i)
    if (!rot[i].empty()) {
      continuous(rot[i]);
      channel(static_cast<int>(i), "rotation", b.vec4(rot[i]));
    }
  // The first keyframe is also each animated node's rest pose (a viewer that does not play shows it).
  doc.nodes[0].translation = xyz_d(body_t.front().cast<double>());
  for (std::size_t i = 0; i < rig.nodes.size(); ++i)
    if (!rot[i].empty()) doc.nodes[i].rotation = {rot[i][0].x(), rot[i][0].y(), rot[i][0].z(), rot[i][0].w()};

  // Foot paths: the recorded feet (BC frame) placed with the body as drawn, one strip per leg.
  Eigen::AlignedBox2d area;
  for (const auto& p : body_pose) area.extend(p.translation().head<2>());
  if (opt.foot_paths) {
    tinygltf::Node paths;
    paths.name = "foot_paths";
    std::vector<std::string> missing;
    std::vector<std::array<const record::SignalColumn*, 3>> cols;
    for (const auto& leg : m.legs) {
      auto& c = cols.emplace_back();
      for (int a = 0; a < 3; ++a) {
        const auto name = record::leg_signal(leg.name, std::string("foot.") + "xyz"[a]);
        c[static_cast<std::size_t>(a)] = signals.find(name);
        if (!c[static_cast<std::size_t>(a)]) missing.push_back(name);
      }
    }
    if (!missing.empty())
      throw InputError(at_file(signals), "", fmt::format("--foot-paths needs {}, which the run does not record ({} foot signals missing)", missing.front(), missing.size()),
                       "a walking run records leg.<LEG>.foot.x|y|z");
    for (std::size_t l = 0; l < m.legs.size(); ++l) {
      std::vector<Eigen::Vector3f> pts;
      for (std::size_t r = 0; r < signals.rows(); ++r) {
        const double t = signals.time()[r];
        if (t < start - 1e-9 || t > end + 1e-9 || !cols[l][0]->present[r] || !cols[l][1]->present[r] || !cols[l][2]->present[r]) continue;
        const Eigen::Vector3d bc(cols[l][0]->values[r], cols[l][1]->values[r], cols[l][2]->values[r]);
        const auto i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t + 1e-9) - times.begin()) - 1;
        const Eigen::Vector3d w = body_pose[i] * (m.legs[l].attachment + bc);
        pts.push_back(w.cast<float>());
        area.extend(w.head<2>());
      }
      if (pts.size() < 2) continue;
      tinygltf::Node n;
      n.name = m.legs[l].name + "_foot_path";
      n.mesh = b.line_strip(n.name, pts, b.material(render::leg_colour(l)));
      paths.children.push_back(b.node(std::move(n)));
    }
    world.children.push_back(b.node(std::move(paths)));
  }
  std::string ground_what;
  if (opt.ground) {
    const double margin = std::max(0.5, m.body_length);
    const Eigen::AlignedBox2d a(area.min() - Eigen::Vector2d::Constant(margin), area.max() + Eigen::Vector2d::Constant(margin));
    auto g = make_ground(run, a);
    tinygltf::Node n;
    n.name = "ground";
    n.mesh = b.triangles("ground", g.mesh, b.material({0.55f, 0.55f, 0.5f}));
    world.children.push_back(b.node(std::move(n)));
    ground_what = g.what;
  }
  const int world_node = b.node(std::move(world));

  doc.animations.push_back(std::move(anim));
  tinygltf::Scene scene;
  scene.name = m.name;
  scene.nodes = {world_node};
  doc.scenes.push_back(scene);
  doc.defaultScene = 0;
  // What the file is of; animation time 0 is run time `start`.
  tinygltf::Value::Object extras;
  extras["scenario"] = tinygltf::Value(run.loaded.file.string());
  extras["model_fingerprint"] = tinygltf::Value(m.fingerprint);
  extras["run_time_at_animation_start_s"] = tinygltf::Value(start);
  extras["units"] = tinygltf::Value(std::string("m, rad; node world turns the engine's z-up frame to glTF's y-up"));
  doc.asset.extras = tinygltf::Value(extras);
  if (summary) {
    summary->start = start;
    summary->end = end;
    summary->samples = times.size();
    summary->nodes = doc.nodes.size();
    summary->channels = doc.animations[0].channels.size();
    summary->triangles = triangles;
    summary->ground = ground_what;
  }
  return b.glb();
}

}  // namespace blaberus::gltf
