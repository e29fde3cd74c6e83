#pragma once
// A CSV of columns of equal length under one header line ("t [s]", "p_gauge [kPa]"), for tasks
// whose data is a table rather than a signal log (the actuator rig, the joint step). Doubles are
// printed in their shortest round-trip form. Written atomically.
#include <filesystem>
#include <string>
#include <vector>

namespace blaberus::record {

void write_columns_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
                       const std::vector<const std::vector<double>*>& columns);

}  // namespace blaberus::record
