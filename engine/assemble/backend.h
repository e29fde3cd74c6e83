#pragma once
// The plant factory: one entry per backend (`backend:` in a scenario). An entry can say what its
// plant accepts and measures without opening it (so a controller is checked against it first and
// the real robot's boards are opened once), and opens the plant at a start pose together with
// everything a run needs from it besides the Plant: the signals of its ground truth, its own
// metrics, events and files. Adding a backend is one entry in backends() (backend.cpp) and one
// PlantRig; no task changes.
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "dsl/scenario.h"
#include "model/model.h"
#include "pneumatics/pneumatic_model.h"
#include "record/run_folder.h"
#include "record/signal_registry.h"
#include "seam/clock.h"
#include "seam/contact_event.h"
#include "seam/interfaces.h"
#include "seam/plant.h"

namespace blaberus::sim {
struct RobotDynamics;
}

namespace blaberus::assemble {

struct AirRamps;

// What a backend's plant will be, known before it is opened.
struct PlantDeclaration {
  seam::PlantInterfaces interfaces;
  seam::Clock clock;                // the plant's base tick
  seam::Ticks control_period = 1;   // base ticks per control tick
  bool uses_pneumatics = false;     // valve duties on some joint: the robot's pneumatics must be compiled
  bool has_ground = false;          // the plant has a ground the feet can stand on
  // The plant keeps wall-clock time (the real robot): a full signal-file ring drops rows and
  // counts them rather than stall the loop. Simulations wait, so they never lose a row.
  bool real_time = false;
};

// An opened plant and what only it knows.
class PlantRig {
 public:
  virtual ~PlantRig() = default;
  virtual seam::Plant& plant() = 0;
  virtual const char* label() const = 0;  // for report titles: "Bullet", "kinematic"

  // Its ground truth as signals (README "Signals"), registered before the registry freezes and
  // set at every logged control tick, after the sensors were read.
  virtual void add_signals(record::SignalRegistry& registry, int decimation) = 0;
  virtual void set_signals(record::SignalRegistry& registry) const = 0;

  // For the walking metrics and drawings:
  virtual bool body_in_world() const = 0;     // the body pose is simulated; else it stays at the origin
  virtual bool feet_meet_ground() const = 0;  // foot contact belongs in the footfall analysis
  virtual double standing_height() const { return 0; }  // body origin above the ground when the feet just touch [m]
  virtual double ground_z(double /*x*/, double /*y*/) const { return 0; }  // world height of the ground under (x, y) [m]
  virtual double air_used_std_litres() const { return 0; }
  virtual std::vector<seam::ContactEvent> contact_events() const { return {}; }

  // The plant's own part of walking_metrics.json and its own files in the run folder.
  virtual void add_metrics(nlohmann::json& /*metrics*/) const {}
  // The rigid-body model and the muscles, for analyses of the finished run (null: none).
  virtual const sim::RobotDynamics* robot_dynamics() const { return nullptr; }
  virtual const pneumatics::PneumaticModel* pneumatic_model() const { return nullptr; }
  virtual void write_files(const record::RunFolder& /*run*/) const {}
  // The air ramps before and after the controller's run (the real robot, assemble/air_ramps.h);
  // null for a plant that starts precharged.
  virtual AirRamps* air_ramps() { return nullptr; }
};

struct Backend {
  dsl::BackendKind kind;
  // Everything about the scenario this backend refuses, before a run folder exists (InputError
  // naming the key).
  void (*validate)(const dsl::LoadedScenario& loaded, const model::Model& model);
  PlantDeclaration (*declare)(const dsl::LoadedScenario& loaded, const model::Model& model);
  // The plant at joint angles q0 (model order), placed and precharged as the scenario says.
  // `pneumatics` is the robot's compiled pneumatics when the declaration uses them, else null;
  // it outlives the rig.
  std::unique_ptr<PlantRig> (*open)(const dsl::LoadedScenario& loaded, const model::Model& model,
                                    const pneumatics::PneumaticModel* pneumatics, const std::vector<double>& q0);
};

// The entry for the scenario's `backend:`; InputError at `backend` for one that has none yet.
const Backend& backend_for(const dsl::LoadedScenario& loaded);

// The entries (backend.cpp); each backend's functions live in its own file.
Backend kinematic_backend();
Backend bullet_backend();

}  // namespace blaberus::assemble
