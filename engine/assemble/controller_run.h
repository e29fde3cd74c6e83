#pragma once
// One way to assemble a run of the walking controller, for every task and backend:
//
//   the scenario's backend declares its plant  ->  the controller is built against the
//   declaration (seam::check_compatible; nothing is opened yet)  ->  the plant is opened at the
//   controller's first pose (or walking.initial.pose)  ->  the run's signals are registered: the
//   controller's, the sensors' and the plant's ground truth (record/signal_scheme.h)  ->  run.
//
//   record::SignalRegistry registry;
//   assemble::ControllerRun run(loaded, model, plan, registry, {.log_decimation = 10, .files = run_dir});
//   const auto result = run.run({.duration = 12.0, .duration_key = "walking.duration"});
//   // the registry is closed: signals.csv is final and run.memory() holds what the analysis reads
#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "assemble/backend.h"
#include "assemble/gait_plan.h"
#include "common/progress.h"
#include "control/walking_controller.h"
#include "record/event_log.h"
#include "record/memory_sink.h"
#include "record/run_folder.h"
#include "record/signal_registry.h"
#include "record/writer_thread.h"
#include "seam/run_loop.h"

namespace blaberus::assemble {

struct RecordingOptions {
  int log_decimation = 1;          // control ticks per logged row
  std::vector<std::string> keep;   // signal globs the in-memory copy keeps (empty: every signal)
  std::filesystem::path files;     // signals.csv / signals.h5 go into this folder; empty: memory only
  dsl::SignalFormat format = dsl::SignalFormat::Csv;
};

struct RunControl {
  double duration = 0;             // [s] of plant time
  std::string duration_key = "walking.duration";  // named when the duration does not fit the clock
  const std::atomic<bool>* stop = nullptr;
  Progress* progress = nullptr;    // "<label> t / duration" at every logged row
  std::string progress_label = "walking";
  // When given: every fault is written to events.jsonl and the manifest's "faults" as it is
  // raised; after the run the plant's contact events go to events.jsonl and the recording's
  // statistics (rows, rows dropped by a real-time loop) to the manifest's "signals".
  record::RunFolder* folder = nullptr;
};

// The joint angles a run starts at (model order): walking.initial.pose, or else the walking
// controller's first targets. The board emulator starts its plant there too.
std::vector<double> controller_start_pose(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan,
                                          const pneumatics::PneumaticModel* pneumatics, const seam::PlantInterfaces& interfaces);

class ControllerRun {
 public:
  // InputError for a controller that does not fit the plant, before the plant is opened. Leaves
  // `registry` frozen, with the run's signals, the in-memory copy and the files attached.
  ControllerRun(const dsl::LoadedScenario& loaded, const model::Model& model, const GaitPlan& plan, record::SignalRegistry& registry,
                const RecordingOptions& recording);
  ~ControllerRun();
  ControllerRun(const ControllerRun&) = delete;
  ControllerRun& operator=(const ControllerRun&) = delete;

  // Runs the loop, then closes the registry. Never throws for what happens in the loop (see
  // seam::RunLoop): the result says how it ended. Throws RunError when the signal files fail.
  seam::RunResult run(const RunControl& control);

  // "" or a sentence for the report: the rows a real-time loop could not write.
  std::string recording_note() const;
  // Rows the signal files lack because a real-time loop found the ring full (0 for simulations).
  std::uint64_t rows_dropped() const { return files_ ? files_->stats().dropped : 0; }

  const PlantDeclaration& declaration() const { return declaration_; }
  control::WalkingController& controller() { return *controller_; }
  const control::WalkingController& controller() const { return *controller_; }
  PlantRig& rig() { return *rig_; }
  const PlantRig& rig() const { return *rig_; }
  const record::MemorySink& memory() const { return *memory_; }
  record::MemorySink& memory() { return *memory_; }
  double plant_seconds() const;  // plant time now [s]

 private:
  void add_signals(int decimation);
  void set_signals(const seam::Sensors& sensors);
  void record_fault(const seam::Fault& fault);

  const model::Model& model_;
  record::SignalRegistry& registry_;
  int decimation_;
  const Backend& backend_;
  PlantDeclaration declaration_;
  std::optional<pneumatics::PneumaticModel> pneumatics_;
  std::unique_ptr<control::WalkingController> controller_;
  std::unique_ptr<PlantRig> rig_;
  record::MemorySink* memory_ = nullptr;  // owned by the registry
  record::WriterThread* files_ = nullptr;  // owned by the registry; null without files
  struct LegSignals {
    record::SignalId target[3], foot[3], stance, pep;
    record::SignalId force_control, normal_force;  // stance control only
  };
  std::vector<record::SignalId> q_, q_des_;
  std::vector<LegSignals> legs_;
  record::SignalId stance_speed_;
  // Stance control only: the pressure demand per line, the body seen from the stance feet.
  std::vector<record::SignalId> demand_;
  record::SignalId body_height_, body_roll_, body_pitch_;
  record::RunFolder* folder_ = nullptr;
  std::unique_ptr<record::EventLog> events_;
  nlohmann::ordered_json faults_ = nlohmann::ordered_json::array();
};

}  // namespace blaberus::assemble
