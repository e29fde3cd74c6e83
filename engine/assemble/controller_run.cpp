#include "assemble/controller_run.h"

#include <fmt/format.h>

#include <algorithm>

#include <cmath>
#include <limits>

#include "assemble/air_ramps.h"
#include "assemble/controller_setup.h"
#include "assemble/scenario_pneumatics.h"
#include "record/signal_files.h"
#include "record/signal_scheme.h"

namespace blaberus::assemble {

std::vector<double> controller_start_pose(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan,
                                          const pneumatics::PneumaticModel* pneumatics, const seam::PlantInterfaces& interfaces) {
  std::vector<double> q0 = initial_pose(loaded, model);
  if (!q0.empty()) return q0;
  const control::WalkingController c(walking_controller_setup(loaded, model, plan, pneumatics, 1.0 / loaded.scenario.gait.control_rate.si, q0), interfaces);
  return {c.joint_targets().begin(), c.joint_targets().end()};
}

ControllerRun::ControllerRun(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan,
                             record::SignalRegistry& registry, const RecordingOptions& recording)
    : model_(model),
      registry_(registry),
      decimation_(recording.log_decimation),
      backend_(backend_for(loaded)),
      declaration_(backend_.declare(loaded, model)) {
  if (declaration_.uses_pneumatics) pneumatics_ = scenario_pneumatics(loaded, model, true);
  const pneumatics::PneumaticModel* pm = pneumatics_ ? &*pneumatics_ : nullptr;
  std::vector<double> q0 = initial_pose(loaded, model);
  controller_ = std::make_unique<control::WalkingController>(
      walking_controller_setup(loaded, model, plan, pm, 1.0 / loaded.scenario.gait.control_rate.si, q0), declaration_.interfaces);
  // The plant starts where the controller wants to be, so the run has no start-up transient.
  if (q0.empty()) q0.assign(controller_->joint_targets().begin(), controller_->joint_targets().end());
  rig_ = backend_.open(loaded, model, pm, q0);
  memory_ = &registry_.attach(std::make_unique<record::MemorySink>(recording.keep));
  add_signals(decimation_);
  if (!recording.files.empty())
    files_ = &record::attach_signal_files(registry_, recording.files,
                                          {.csv = recording.format == dsl::SignalFormat::Csv,
                                           .hdf5 = recording.format == dsl::SignalFormat::Hdf5,
                                           .when_full = declaration_.real_time ? record::RingFull::Drop : record::RingFull::Block});
  registry_.freeze();
}

ControllerRun::~ControllerRun() = default;

void ControllerRun::add_signals(int d) {
  const seam::PlantLayout& layout = rig_->plant().layout();
  for (int j = 0; j < layout.joint_count(); ++j) {
    q_.push_back(registry_.add(record::joint_signal(layout.joint_name(j), "q"), "rad", d));
    q_des_.push_back(registry_.add(record::joint_signal(layout.joint_name(j), "q_des"), "rad", d));
  }
  for (const auto& leg : model_.legs) {
    LegSignals s;
    for (int i = 0; i < 3; ++i) {
      const char axis[2] = {"xyz"[i], '\0'};
      s.target[i] = registry_.add(record::leg_signal(leg.name, std::string("target.") + axis), "m", d);
      s.foot[i] = registry_.add(record::leg_signal(leg.name, std::string("foot.") + axis), "m", d);
    }
    s.stance = registry_.add(record::leg_signal(leg.name, "stance"), "1", d);
    s.pep = registry_.add(record::leg_signal(leg.name, "pep_target"), "m", d);
    if (controller_->stance_control()) {
      s.force_control = registry_.add(record::leg_signal(leg.name, "force_control"), "1", d);
      s.normal_force = registry_.add(record::leg_signal(leg.name, "normal_force"), "N", d);
    }
    legs_.push_back(s);
  }
  stance_speed_ = registry_.add(record::kStanceSpeedSignal, "m/s", d);
  if (controller_->stance_control()) {
    for (int j = 0; j < layout.joint_count(); ++j)
      for (const char* side : {"p_demand.flexor", "p_demand.extensor"})
        demand_.push_back(registry_.add(record::joint_signal(layout.joint_name(j), side), "Pa", d));
    body_height_ = registry_.add("stance_control.body_height", "m", d);
    body_roll_ = registry_.add("stance_control.body_roll", "rad", d);
    body_pitch_ = registry_.add("stance_control.body_pitch", "rad", d);
  }
  rig_->add_signals(registry_, d);
}

void ControllerRun::set_signals(const seam::Sensors& sensors) {
  const auto& c = *controller_;
  const auto qt = c.joint_targets();
  for (std::size_t j = 0; j < q_.size(); ++j) {
    registry_.set(q_[j], sensors.joint(static_cast<int>(j)).angle.value_or(std::numeric_limits<double>::quiet_NaN()));
    registry_.set(q_des_[j], qt[j]);
  }
  for (std::size_t l = 0; l < legs_.size(); ++l) {
    const auto& s = legs_[l];
    for (int i = 0; i < 3; ++i) {
      registry_.set(s.target[i], c.foot_targets()[l](i));
      registry_.set(s.foot[i], c.feet_measured()[l](i));
    }
    registry_.set(s.stance, c.stance(static_cast<int>(l)) ? 1.0 : 0.0);
    registry_.set(s.pep, c.pep_target(static_cast<int>(l)));
  }
  registry_.set(stance_speed_, c.stance_speed());
  if (const auto* sc = c.stance_control()) {
    for (std::size_t l = 0; l < legs_.size(); ++l) {
      registry_.set(legs_[l].force_control, sc->stance_weight(static_cast<int>(l)));
      registry_.set(legs_[l].normal_force, sc->foot_forces().force[l].dot(sc->body().normal));
    }
    for (std::size_t i = 0; i < demand_.size(); ++i) registry_.set(demand_[i], sc->demands()[i]);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    registry_.set(body_height_, sc->body().valid ? sc->body().height : nan);
    registry_.set(body_roll_, sc->body().valid ? sc->body().roll : nan);
    registry_.set(body_pitch_, sc->body().valid ? sc->body().pitch : nan);
  }
  rig_->set_signals(registry_);
}

void ControllerRun::record_fault(const seam::Fault& f) {
  const auto& layout = rig_->plant().layout();
  nlohmann::ordered_json j{{"fault", std::string(seam::to_string(f.kind))},
                           {"joint", f.joint >= 0 && f.joint < layout.joint_count() ? nlohmann::ordered_json(layout.joint_name(f.joint))
                                                                                     : nlohmann::ordered_json(nullptr)},
                           {"message", f.message}};
  if (events_) events_->append(f.time.seconds, "fault", j);
  j["t"] = f.time.seconds;
  faults_.push_back(j);
  if (folder_) folder_->set_field("faults", faults_);
}

std::string ControllerRun::recording_note() const {
  if (!files_) return {};
  const auto dropped = files_->stats().dropped;
  if (dropped == 0) return {};
  return fmt::format("The signal files lack {} of {} rows: the disk could not keep up with the real-time loop (the metrics "
                     "use every row).", dropped, registry_.rows_sampled());
}

double ControllerRun::plant_seconds() const { return rig_->plant().clock().seconds(rig_->plant().now()); }

seam::RunResult ControllerRun::run(const RunControl& control) {
  seam::Plant& plant = rig_->plant();
  folder_ = control.folder;
  if (folder_) events_ = std::make_unique<record::EventLog>(folder_->file("events.jsonl"));
  plant.on_fault([this](const seam::Fault& f) { record_fault(f); });

  seam::RunLoop loop(plant, plant.clock().rate_from_ticks("control period", declaration_.control_period));
  seam::RunOptions ro;
  ro.duration = plant.clock().ticks(control.duration_key, control.duration);
  ro.stop = control.stop;
  memory_->reserve(static_cast<std::size_t>(ro.duration / declaration_.control_period + 1));
  if (control.progress) control.progress->update(control.progress_label, 0, 1);
  const auto observe = [&](const seam::StepView& v) {
    if (v.step % decimation_ != 0) return;
    set_signals(v.sensors);
    registry_.sample(v.step, v.time.seconds);
    if (control.progress) control.progress->update(control.progress_label, static_cast<std::size_t>(v.time.seconds * 1e3),
                                                   static_cast<std::size_t>(control.duration * 1e3), "ms simulated");
  };
  // On the real robot the air comes up before the controller's first tick and goes down after a
  // normal end (assemble/air_ramps.h); the controller's run keeps plant time from 0.
  AirRamps* ramps = rig_->air_ramps();
  const AirRampRun ramp_run{plant, control.stop, decimation_, folder_ ? folder_->file("pressurisation.csv") : std::filesystem::path()};
  seam::RunResult result;
  if (ramps) result = run_air_ramp(*ramps, "up", ramp_run);
  if (result.ok()) {
    if (ramps) plant.reset();
    ro.safe_state_at_end = !ramps;
    result = loop.run(ro, [this](const seam::Sensors& s, seam::Commands& c) { (*controller_)(s, c); }, observe);
    if (ramps && result.ok()) {
      const auto down = run_air_ramp(*ramps, "down", ramp_run);
      if (!down.ok()) result.status = down.status, result.faults = down.faults, result.error = "during the air ramp down" + (down.error.empty() ? std::string() : ": " + down.error);
    }
  }
  if (control.progress) {
    // The last logged tick is before the end; the closing line shows where the run stopped.
    control.progress->update(control.progress_label, static_cast<std::size_t>(std::max(0.0, plant.clock().seconds(result.end - result.start)) * 1e3),
                             static_cast<std::size_t>(control.duration * 1e3), "ms simulated");
    control.progress->finish();
  }
  plant.on_fault({});
  registry_.close();
  if (folder_) {
    nlohmann::ordered_json stats{{"rows", registry_.rows_sampled()}};
    if (files_) {
      const auto st = files_->stats();
      stats["ring_full"] = std::string(record::to_string(declaration_.real_time ? record::RingFull::Drop : record::RingFull::Block));
      stats["rows_dropped"] = st.dropped;
      stats["ring_full_waits"] = st.blocked;
      // Where the log has holes: the row (step) after which rows are missing, and how many.
      nlohmann::ordered_json gaps = nlohmann::ordered_json::array();
      for (const auto& g : files_->gaps()) {
        gaps.push_back({{"after_step", g.after_tick}, {"rows", g.rows}});
        if (events_) events_->append(plant.clock().seconds(g.after_tick * declaration_.control_period), "gap", {{"after_step", g.after_tick}, {"rows", g.rows}});
      }
      stats["gaps"] = gaps;
    }
    folder_->set_field("signals", stats);
  }
  if (events_) {
    for (const auto& e : rig_->contact_events())
      events_->append(e.t, "contact",
                      {{"leg", e.leg >= 0 ? nlohmann::ordered_json(model_.legs[static_cast<std::size_t>(e.leg)].name) : nlohmann::ordered_json("body")},
                       {"part", e.part},
                       {"start", e.start}});
    events_->close();
  }
  return result;
}

}  // namespace blaberus::assemble
