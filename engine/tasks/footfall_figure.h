#pragma once
// The footfall diagram shared by the gait and walking figures (the seed's figures 33 and 37):
// one row per leg, the first leg at the top, swing drawn as a thick bar.
#include <string>
#include <utility>
#include <vector>

#include "plot/figure.h"

namespace blaberus::tasks {

using TimeSpans = std::vector<std::pair<double, double>>;  // [from, to] in s

// `swing[l]` are the commanded swing phases of leg l. `off_ground`, when given (one entry per
// leg), draws the measured foot-off-the-ground phases as thin bars just under each row.
plot::Figure footfall_figure(const std::vector<std::string>& legs, const std::vector<TimeSpans>& swing,
                             const std::vector<TimeSpans>& off_ground = {});

// The spans where flag[i] is 0, from the sample that starts each to the sample that ends it
// (the last sample when it runs to the end). Lengths of t and flag must match (else empty).
TimeSpans spans_where_zero(const std::vector<double>& t, const std::vector<char>& flag);

}  // namespace blaberus::tasks
