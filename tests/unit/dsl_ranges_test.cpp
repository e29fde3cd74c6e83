// Every physical key of the scenario language has a plausible range: the schema states it
// (x-range) and the parser refuses a value outside it, naming the range.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "dsl/scenario.h"
#include "test_support.h"

namespace blaberus::dsl {
namespace {

// The unit kind of a value's schema (x-unit-of), looking through alternatives and list items.
std::string unit_of(const nlohmann::json& s) {
  if (!s.is_object()) return {};
  if (s.contains("x-unit-of")) return s["x-unit-of"];
  if (s.contains("anyOf"))
    for (const auto& alt : s["anyOf"])
      if (auto u = unit_of(alt); !u.empty()) return u;
  if (s.contains("items")) return unit_of(s["items"]);
  return {};
}

// An overlay's key may be null (to remove its base's value): the schema wraps it as
// anyOf [the key's schema, null], an overlay of an overlay twice. The bounds sit on one of the layers.
bool has_range(const nlohmann::json& v) { return v.contains("x-range") && !v["x-range"][0].is_null() && !v["x-range"][1].is_null(); }

const nlohmann::json& without_null(const nlohmann::json& s, bool& bounded) {
  bounded = bounded || (s.is_object() && has_range(s));
  if (s.is_object() && s.contains("anyOf") && s["anyOf"].size() == 2)
    for (std::size_t i = 0; i < 2; ++i)
      if (s["anyOf"][i] == nlohmann::json{{"type", "null"}}) return without_null(s["anyOf"][1 - i], bounded);
  return s;
}

void unbounded(const nlohmann::json& s, const std::string& path, std::set<std::string>& out) {
  if (!s.is_object()) return;
  if (s.contains("properties"))
    for (const auto& [k, raw] : s["properties"].items()) {
      bool bounded = false;
      const nlohmann::json& v = without_null(raw, bounded);
      const std::string p = path.empty() ? k : path + "." + k;
      const std::string u = unit_of(v);
      if (!u.empty() && u != "dimensionless number" && !bounded) out.insert(p + " (" + u + ")");
      unbounded(v, p, out);
    }
  for (const char* key : {"then", "else"})
    if (s.contains(key)) unbounded(s[key], path, out);
  if (s.contains("anyOf"))
    for (const auto& alt : s["anyOf"]) unbounded(alt, path, out);
  if (s.contains("items")) unbounded(s["items"], path + "[]", out);
  if (s.contains("additionalProperties") && s["additionalProperties"].is_object()) unbounded(s["additionalProperties"], path + ".*", out);
}

TEST(Ranges, EveryPhysicalKeyHasAMinimumAndAMaximum) {
  std::set<std::string> missing;
  unbounded(scenario_schema(), "", missing);
  std::string list;
  for (const auto& m : missing) list += "\n  " + m;
  EXPECT_TRUE(missing.empty()) << missing.size() << " physical keys without both bounds:" << list;
}

TEST(Ranges, AValueOutsideItsRangeIsRefusedNamingTheRange) {
  const auto r = test::run_cli("validate scenarios/air_walking_tripod.yaml --set 'robot.pneumatics.supply.regulator_pressure_gauge=1e9 psi'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'robot.pneumatics.supply.regulator_pressure_gauge': value '1e9 psi' is above the maximum 150 psi"),
            std::string::npos)
      << r.output;
  const auto s = scenario_schema();
  EXPECT_EQ(s["else"]["properties"]["walking"]["properties"]["duration"]["x-range"], nlohmann::json::array({"1 ms", "100000 s"}));
}

}  // namespace
}  // namespace blaberus::dsl
