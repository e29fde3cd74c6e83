#pragma once
// A puppet file from a finished run: the joint targets it recorded (joint.<LEG>.<joint>.q_des,
// and leg.<LEG>.stance where recorded), at its log rate or resampled to a lower one.
#include <filesystem>

#include "puppet/puppet_file.h"

namespace blaberus::assemble {

struct RecordedPuppet {
  puppet::PuppetFile file;
  double log_rate = 0;   // [Hz] the run's rows per second
  std::string status;    // the run's status in its manifest ("" without one)
};

// `run`: a run folder (its signals.csv, else signals.h5) or a signal file. `rate` [Hz]: 0 for the
// run's log rate; a lower rate resamples (linear between logged rows), a higher one is refused.
// InputError naming the file for a run without joint targets, with gaps in them, or a bad rate.
RecordedPuppet record_puppet(const std::filesystem::path& run, double rate);

}  // namespace blaberus::assemble
