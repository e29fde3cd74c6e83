// MuJoCo as the yardstick of the walking benchmarks (walking_bench.cpp): the same Robot V as
// BM_RigidOnlyStandingBullet, exported by the engine's URDF exporter (`blaberus export urdf`),
// standing on a plane in ground_walking_tripod's start pose (bench::standing_start) under the
// same joint torques (the inverse statics' standing torques plus a PD of 40 N m/rad and
// 0.5 N m s/rad) at the same 1 ms step, rigid only. MuJoCo (Debian's libmujoco-dev 2.2.2) is a
// dependency of this benchmark alone; tests/bench/CMakeLists.txt leaves this file out when it is
// missing.
//
// How the URDF becomes a free-standing MuJoCo model on 2.2.2 (which has no model-editing API):
//  1. the exported URDF gets a <mujoco><compiler .../></mujoco> element: fusestatic="false" keeps
//     the body a body (by default the root link is fused into the world and its 10 kg vanish),
//     inertiafromgeom="false" keeps the robot file's masses and inertias instead of the meshes',
//     meshdir points at a copy of the meshes (MuJoCo strips the file:// paths to file names);
//  2. mj_loadXML reads it with the root link welded to the world (MuJoCo's URDF reader makes no
//     floating base), mj_saveLastXML writes the compiled model back as MJCF;
//  3. the MJCF text gets a <freejoint/> in the root body and a ground plane in the worldbody, and
//     is loaded again. Every link stays a body with its mass and inertia (the feet's fixed joints
//     make bodies without joints and, as in the URDF, without mass), the body keeps its 10 kg:
//     the engine model's 14.97 kg in all.
// After compiling: the robot's geoms meet the plane but not each other (as the Bullet world: no
// self-collision), the body's centre of mass is put where the robot file has it (where the URDF
// exporter now writes the body's inertial too, to 9 digits), gravity and friction are the
// scenario's, contacts are stiffer than MuJoCo's default (below). Solver and integrator are
// MuJoCo's defaults (Newton, Euler); collision shapes are the exported meshes' convex hulls
// (Bullet: spheres at the feet, capsules, a box).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "assemble/bullet_rig.h"
#include "mesh/robot_meshes.h"
#include "sim/robot_dynamics.h"
#include "standing_start.h"
#include "tasks/task.h"
#include "urdf/urdf_export.h"

namespace {

using namespace blaberus;
namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

// Inserts `what` after the end of the first tag that starts with `tag_start`.
std::string insert_after_tag(const std::string& text, const std::string& tag_start, const std::string& what) {
  const auto at = text.find(tag_start);
  if (at == std::string::npos) throw std::runtime_error("MJCF has no " + tag_start);
  const auto end = text.find('>', at);
  if (end == std::string::npos || text[end - 1] == '/') throw std::runtime_error("MJCF: " + tag_start + " is not an open tag");
  return text.substr(0, end + 1) + what + text.substr(end + 1);
}

mjModel* load_xml(const fs::path& file) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
  if (!m) throw std::runtime_error("MuJoCo cannot load " + file.string() + ": " + error);
  return m;
}

struct MujocoRobot {
  mjModel* m = nullptr;
  std::vector<int> qpos, dof;  // per engine joint
  std::vector<double> q0;      // the PD's targets: bench::standing_start's joints
  std::vector<double> hold;    // bench::standing_start's standing torques
  std::vector<double> start;   // qpos of the start: feet just touching, body level
  double engine_mass = 0;
};

MujocoRobot build() {
  const auto& loaded = bench::standing_scenario();
  const auto& stand = bench::standing_start();
  const auto model = tasks::compile_and_validate(loaded);
  const auto meshes = mesh::load_robot_meshes(loaded.scenario.robot, model, &loaded.sources, "robot.");
  const auto world = assemble::bullet_world_options(loaded.scenario.dynamics);
  const auto rd = sim::robot_dynamics(model, &loaded.sources);

  const fs::path dir = fs::temp_directory_path() / "blaberus-mujoco-bench";
  fs::remove_all(dir);
  fs::create_directories(dir / "meshes");
  // MuJoCo looks for every mesh by file name in meshdir: copy them there.
  std::map<std::string, fs::path> files;
  auto add_mesh = [&](const mesh::SegmentMesh& s) {
    if (s.file.empty()) return;
    const auto name = s.file.filename().string();
    const auto [it, fresh] = files.emplace(name, s.file);
    if (!fresh && it->second != s.file) throw std::runtime_error("two meshes named " + name);
    if (fresh) fs::copy_file(s.file, dir / "meshes" / name);
  };
  add_mesh(meshes.body);
  for (const auto& [type, segs] : meshes.legs)
    for (const auto& [seg, s] : segs) add_mesh(s);

  std::string urdf = urdf::export_urdf(model, meshes);
  // A left leg's mesh is its right twin mirrored (scale y < 0); MuJoCo 2.2.2's URDF reader names
  // both meshes after the file and fails on the repeated name: the mirrored ones get a copy of
  // the file of their own.
  for (std::size_t at = urdf.find("<mesh filename=\""); at != std::string::npos; at = urdf.find("<mesh filename=\"", at + 1)) {
    const auto end = urdf.find("/>", at);
    const auto scale = urdf.find("scale=\"", at);
    if (scale > end || urdf.compare(urdf.find(' ', scale), 2, " -") != 0) continue;
    const auto name_at = urdf.rfind('/', urdf.find('"', at + 16)) + 1;
    const auto name = urdf.substr(name_at, urdf.find('"', name_at) - name_at);
    if (!fs::exists(dir / "meshes" / ("mirrored_" + name))) fs::copy_file(dir / "meshes" / name, dir / "meshes" / ("mirrored_" + name));
    urdf.insert(name_at, "mirrored_");
  }
  const std::string mujoco = "\n  <mujoco><compiler fusestatic=\"false\" inertiafromgeom=\"false\" meshdir=\"" + (dir / "meshes").string() +
                             "\" discardvisual=\"false\"/></mujoco>";
  const auto robot_tag = urdf.find("<robot");
  urdf = urdf.substr(0, urdf.find('>', robot_tag) + 1) + mujoco + urdf.substr(urdf.find('>', robot_tag) + 1);
  write_text(dir / "robot.urdf", urdf);

  mjModel* welded = load_xml(dir / "robot.urdf");
  char error[1000] = "";
  const bool saved = mj_saveLastXML((dir / "welded.xml").c_str(), welded, error, sizeof error);
  mj_deleteModel(welded);
  if (!saved) throw std::runtime_error(std::string("mj_saveLastXML: ") + error);
  std::string mjcf = read_text(dir / "welded.xml");
  // The saved <compiler> drops inertiafromgeom="false", and the reloaded MJCF would give the
  // foot links (no inertial in the URDF) their meshes' mass, 3.7 g each.
  const auto compiler = mjcf.find("<compiler ");
  if (compiler == std::string::npos) throw std::runtime_error("MJCF has no <compiler>");
  mjcf.insert(compiler + 10, "inertiafromgeom=\"false\" ");
  mjcf = insert_after_tag(mjcf, "<body name=\"base_link\"", "\n      <freejoint name=\"base_free\"/>");
  mjcf = insert_after_tag(mjcf, "<worldbody", "\n    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"1\"/>");
  write_text(dir / "robot.xml", mjcf);

  MujocoRobot r;
  r.m = load_xml(dir / "robot.xml");
  mjModel* m = r.m;
  m->opt.timestep = 1e-3;
  m->opt.gravity[0] = m->opt.gravity[1] = 0;
  m->opt.gravity[2] = -loaded.scenario.dynamics.gravity.si;
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  for (int g = 0; g < m->ngeom; ++g) {
    if (g != floor && m->geom_contype[g] != 0) m->geom_conaffinity[g] = 0;  // robot: the plane only
    m->geom_friction[3 * g] = world.foot_friction;
    // Stiffer contacts than MuJoCo's default time constant of 20 ms (under which the loaded feet
    // sink 5 mm into the plane) for Bullet's rigid ground: 5 ms, five steps (MuJoCo asks for at
    // least two), critically damped.
    m->geom_solref[mjNREF * g] = 5e-3;
    m->geom_solref[mjNREF * g + 1] = 1.0;
  }
  const int base = mj_name2id(m, mjOBJ_BODY, "base_link");
  if (base < 0) throw std::runtime_error("no base_link body");
  for (int i = 0; i < 3; ++i) m->body_ipos[3 * base + i] = rd.body_com[i];
  {  // the constants the compiler derived from the old centre of mass (inverse weights, ...)
    mjData* d0 = mj_makeData(m);
    mj_setConst(m, d0);
    mj_deleteData(d0);
  }
  r.engine_mass = model.total_mass;

  for (const auto& leg : model.legs)
    for (int j = 0; j < leg.dof(); ++j) {
      const std::string name = leg.name + "_" + leg.joints[static_cast<std::size_t>(j)];
      const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (id < 0) throw std::runtime_error("no MuJoCo joint " + name);
      r.qpos.push_back(m->jnt_qposadr[id]);
      r.dof.push_back(m->jnt_dofadr[id]);
      r.q0.push_back(stand.q[static_cast<std::size_t>(leg.first_joint + j)]);
      r.hold.push_back(stand.hold[static_cast<std::size_t>(leg.first_joint + j)]);
    }

  // The start: bench::standing_start's body attitude and joints, the body lowered until the
  // lowest geom just touches the plane (bisection on the body height over MuJoCo's own collision
  // test: its feet are the exported meshes, not Bullet's foot spheres).
  const Eigen::Quaterniond att(stand.body.rotation());
  mjData* d = mj_makeData(m);
  auto pose = [&](double z) {
    mj_resetData(m, d);
    d->qpos[2] = z;
    d->qpos[3] = att.w(), d->qpos[4] = att.x(), d->qpos[5] = att.y(), d->qpos[6] = att.z();
    for (std::size_t j = 0; j < r.q0.size(); ++j) d->qpos[r.qpos[j]] = r.q0[j];
    mj_forward(m, d);
    return d->ncon > 0;
  };
  double lo = 0, hi = 1.0;
  if (!pose(lo) || pose(hi)) throw std::runtime_error("the start height search found no touch");
  for (int k = 0; k < 50; ++k) (pose(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  pose(hi);
  r.start.assign(d->qpos, d->qpos + m->nq);
  mj_deleteData(d);
  return r;
}

const MujocoRobot& robot() {
  static const MujocoRobot r = build();
  return r;
}

void pd_step(const MujocoRobot& r, mjData* d) {
  for (std::size_t j = 0; j < r.q0.size(); ++j)
    d->qfrc_applied[r.dof[j]] = r.hold[j] + 40.0 * (r.q0[j] - d->qpos[r.qpos[j]]) - 0.5 * d->qvel[r.dof[j]];
  mj_step(r.m, d);
}

void reset(const MujocoRobot& r, mjData* d) {
  mj_resetData(r.m, d);
  for (int i = 0; i < r.m->nq; ++i) d->qpos[i] = r.start[static_cast<std::size_t>(i)];
  mj_forward(r.m, d);
}

void BM_RigidOnlyMuJoCo(benchmark::State& state) {
  const MujocoRobot* rp = nullptr;
  try {
    rp = &robot();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    for (auto _ : state) {
    }
    return;
  }
  const auto& r = *rp;
  mjData* d = mj_makeData(r.m);
  // It has to be the robot of BM_RigidOnlyStandingBullet and it has to stand: the mass within 1 %
  // of the engine model's; from the start (feet just touching) the body settles into its stance
  // within 1 s, no more than 15 mm lower, and then stays: under 1 mm between 1 s and 2 s, tilted
  // under 2 degrees. (Measured: 11.5 mm, most of it in the first 0.2 s, then still; the Bullet
  // twin settles 5.7 mm. The inverse statics' torques are for the foot points, MuJoCo's feet
  // touch with their meshes, so the PD takes up a little more.)
  const double mass = mj_getTotalmass(r.m);
  reset(r, d);
  const double z0 = d->qpos[2];
  for (int k = 0; k < 1000; ++k) pd_step(r, d);
  const double z1 = d->qpos[2];
  for (int k = 0; k < 1000; ++k) pd_step(r, d);
  const double sag = z1 - z0, creep = d->qpos[2] - z1;
  const double tilt = 2 * std::acos(std::min(1.0, std::abs(d->qpos[3]))) * 180 / M_PI;  // the body quaternion's angle [deg]
  std::string problem;
  if (std::abs(mass - r.engine_mass) > 0.01 * r.engine_mass)
    problem = "MuJoCo model mass " + std::to_string(mass) + " kg, engine model " + std::to_string(r.engine_mass) + " kg";
  else if (std::abs(sag) > 15e-3 || std::abs(creep) > 1e-3 || tilt > 2.0)
    problem = "MuJoCo robot does not stand: body height moved " + std::to_string(sag * 1e3) + " mm in the first second, " +
              std::to_string(creep * 1e3) + " mm in the next, tilt " + std::to_string(tilt) + " deg";
  if (!problem.empty()) {
    state.SkipWithError(problem.c_str());
    for (auto _ : state) {
    }
    mj_deleteData(d);
    return;
  }
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    reset(r, d);
    state.ResumeTiming();
    for (int k = 0; k < 2000; ++k) pd_step(r, d);
    simulated += 2.0;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["body_z_end_in"] = d->qpos[2] / 0.0254;
  state.counters["sag_1s_mm"] = sag * 1e3;
  state.counters["creep_next_1s_mm"] = creep * 1e3;
  state.counters["tilt_deg"] = tilt;
  state.counters["contacts"] = d->ncon;
  state.counters["mass_kg"] = mass;
  state.counters["engine_mass_kg"] = r.engine_mass;
  mj_deleteData(d);
}
BENCHMARK(BM_RigidOnlyMuJoCo)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
