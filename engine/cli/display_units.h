#pragma once
// The units `plot` draws recorded (SI) signals in: the natural ones of the seed's figures by
// default (degrees for angles, kPa for pressures, inches for lengths), or the user's --unit.
#include <string>
#include <vector>

namespace blaberus::cli {

struct DisplayUnit {
  std::string name;      // "deg"; the recorded unit when it is not converted
  double scale = 1.0;    // drawn value = recorded value * scale
  std::string quantity;  // "angle", "pressure", ... ("" when the unit is unknown)
};

// For a column recorded in `recorded` ("rad", "Pa", "m/s", "1", ...): the first of `wanted`
// with the same dimension, else the default for that dimension, else the recorded unit.
// Throws InputError (at --unit) for a wanted unit the scenario language does not know.
DisplayUnit display_unit(const std::string& recorded, const std::vector<std::string>& wanted);

// True when `unit` (a --unit value) has the dimension of `recorded`.
bool same_dimension(const std::string& unit, const std::string& recorded);

}  // namespace blaberus::cli
