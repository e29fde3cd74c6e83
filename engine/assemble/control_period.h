#pragma once
// A controller's period as a whole number of a plant's base ticks (physics steps, pneumatic
// substeps): the plant never drops simulated time between control ticks.
#include <string>

#include "dsl/scenario.h"
#include "seam/clock.h"

namespace blaberus::assemble {

// Base ticks of `step` [s] in one period of `rate_key`'s rate [Hz]; InputError at `rate_key`
// when not whole, naming `step_key` and giving `hint`.
seam::Ticks control_period_ticks(const dsl::LoadedScenario& loaded, const std::string& rate_key, double rate, const std::string& step_key,
                                 double step, const std::string& hint);

}  // namespace blaberus::assemble
