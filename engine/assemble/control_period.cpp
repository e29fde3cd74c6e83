#include "assemble/control_period.h"

#include <fmt/format.h>

#include <cmath>

#include "common/errors.h"

namespace blaberus::assemble {

seam::Ticks control_period_ticks(const dsl::LoadedScenario& loaded, const std::string& rate_key, double rate, const std::string& step_key,
                                 double step, const std::string& hint) {
  const double ratio = 1.0 / (rate * step);
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || std::round(ratio) < 1)
    throw InputError(dsl::source_of(loaded, rate_key), rate_key,
                     fmt::format("the control period is not a whole number of {} ({})", step_key, seam::format_duration(step)), hint);
  return static_cast<seam::Ticks>(std::llround(ratio));
}

}  // namespace blaberus::assemble
