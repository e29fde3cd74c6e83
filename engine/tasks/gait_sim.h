#pragma once
// The gait pipeline of a scenario: foot paths checked against the workspace before a run, then
// control::WalkingController (gait generator -> IK with the scenario's `ik:` method, the swing
// switch fed by forward kinematics of the measured joint angles) on the kinematic plant at the
// control rate, the same controller the Bullet and hardware plants run.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <vector>

#include "dsl/scenario.h"
#include "gait/generator.h"
#include "gait/path_check.h"
#include "model/model.h"
#include "record/signal_registry.h"
#include "sim/run_loop.h"

namespace blaberus::tasks {

struct GaitPlan {
  std::vector<gait::FootPath> paths;       // per leg, canonical order
  std::vector<gait::PepRange> pep_ranges;  // where a PEP target may go (cruse)
  gait::PathReport report;                 // warnings: points inside the margin
};

// Checks every leg's nominal cycle and the swings from the ends of its PEP range; a point beyond
// the ROM plus margin is an InputError at gait.<type> naming the leg and the point.
GaitPlan plan_gait(const dsl::LoadedScenario& loaded, const model::Model& model);

struct GaitSimOptions {
  record::SignalRegistry* registry = nullptr;  // signals are registered and sampled when given
  const std::atomic<bool>* stop = nullptr;
  bool keep_traces = true;                     // foot paths and PEP targets at the log rate, in memory
};

struct GaitSimResult {
  sim::RunResult run;
  std::vector<gait::GaitEvent> events;
  std::vector<std::int64_t> clamps, held;      // per leg: PEP clamp events, ticks held at the workspace edge
  std::vector<double> t;                       // trace times [s]
  std::vector<std::vector<double>> pep;        // [leg][sample] PEP target x [m]
  std::vector<std::vector<Eigen::Vector3d>> target, foot;  // [leg][sample] commanded and measured foot [m]
  std::int64_t ik_off_target = 0;              // IK answers whose FK misses the target by > 0.05 in
  double end_time = 0;
};

GaitSimResult simulate_gait(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan,
                            const GaitSimOptions& options = {});

// The initial phase of each leg: gait.cruse.initial_phases, or random from the scenario seed.
std::vector<double> initial_phases(const dsl::Scenario& s);

}  // namespace blaberus::tasks
