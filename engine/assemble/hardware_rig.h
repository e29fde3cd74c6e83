#pragma once
// The hardware backend (`backend: hardware`): Robot V's I/O board behind the seam. What the
// scenario's `hardware:` block names is read and checked here (channel map, pressure calibration,
// table 11 through robot.sensors.calibration, the key file, a serial line's capacity), so
// `blaberus validate` refuses a bad file with its file:line:col before any board is opened.
// The board emulator (blaberus-board) builds its side from the same setup.
#include <memory>

#include "assemble/backend.h"
#include "plant/calibration.h"
#include "plant/channel_map.h"
#include "plant/hardware_plant.h"

namespace blaberus::assemble {

struct HardwareSetup {
  hardware::ChannelMap map;
  std::unique_ptr<hardware::ChannelCalibration> calibration;
  hardware::HardwarePlantOptions options;
  int input_bits = 8;
};

// InputError naming the key or the file:line:col of what is wrong. Reads no key file.
HardwareSetup hardware_setup(const dsl::LoadedScenario& loaded, const model::Model& model, const pneumatics::PneumaticModel& pm);

// The transport's board, not opened (InputError for a missing or loose key file).
std::unique_ptr<hardware::Board> hardware_board(const dsl::LoadedScenario& loaded, const HardwareSetup& setup);

Backend hardware_backend();

}  // namespace blaberus::assemble
