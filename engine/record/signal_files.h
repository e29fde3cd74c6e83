#pragma once
// The usual wiring of a run's recorder: a WriterThread feeding signals.csv and/or signals.h5 in
// the run folder, attached to the registry, so a task writes one line instead of five.
//
//   auto& writer = attach_signal_files(registry, run.dir(), {.csv = true, .hdf5 = true});
//   registry.freeze(); ... registry.close();
//   if (writer.stats().blocked > 0) ... the disk was slower than the control loop
#include <cstddef>
#include <filesystem>

#include "record/signal_registry.h"
#include "record/writer_thread.h"

namespace blaberus::record {

struct SignalFiles {
  bool csv = true;               // signals.csv
  bool hdf5 = false;             // signals.h5
  std::size_t queue_rows = 4096;  // ring size
  RingFull when_full = RingFull::Block;  // Drop for a real-time loop (the count is in the writer's stats)
};

// Throws std::invalid_argument when neither format is chosen.
WriterThread& attach_signal_files(SignalRegistry& registry, const std::filesystem::path& dir,
                                  const SignalFiles& files = {});

}  // namespace blaberus::record
