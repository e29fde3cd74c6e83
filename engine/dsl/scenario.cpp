#include "dsl/scenario.h"

namespace blaberus::dsl {

template <class T>
static T type_tree(const Node& tree, SourceMap* sources) {
  ParseContext ctx;
  T out{};
  read_value(tree, out, "", ctx, {});
  if (!ctx.diags.empty()) throw InputError(std::move(ctx.diags));
  if (sources) *sources = std::move(ctx.sources);
  return out;
}

LoadedScenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  LoadedScenario out;
  out.file = file;
  out.tree = load_resolved(file, overrides);
  out.scenario = type_tree<Scenario>(out.tree, &out.sources);
  if (out.scenario.name.empty()) out.scenario.name = file.stem().string();
  return out;
}

RobotConfig load_robot(const std::filesystem::path& file, const std::vector<Override>& overrides, SourceMap* sources) {
  // A robot file given on its own is addressed with "robot." paths in --set, like in a scenario.
  std::vector<Override> local;
  for (const auto& o : overrides) {
    if (o.path.rfind("robot.", 0) != 0)
      throw InputError({{{"--set " + o.path, 0, 0}, o.path, "with a robot file, override keys start with 'robot.'", ""}});
    local.push_back({o.path.substr(6), o.value});
  }
  Node tree = load_resolved(file, local);
  SourceMap local_sources;
  RobotConfig r = type_tree<RobotConfig>(tree, &local_sources);
  if (sources)
    for (auto& [k, v] : local_sources) (*sources)["robot." + k] = v;
  return r;
}

namespace {

nlohmann::json extends_schema() {
  using nlohmann::json;
  json list = json::object();
  list["type"] = "array";
  list["items"] = json{{"type", "string"}};
  json any = json::array();
  any.push_back(json{{"type", "string"}});
  any.push_back(list);
  json s = json::object();
  s["anyOf"] = any;
  s["description"] = "file(s) this one deep-merges on top of";
  return s;
}

nlohmann::json params_schema() {
  nlohmann::json s = nlohmann::json::object();
  s["type"] = "object";
  s["description"] = "named values for ${name} references";
  return s;
}

// A key an overlay writes as null removes its base's value (dsl/tree.h merge_into): allowed there.
nlohmann::json or_null(nlohmann::json s) { return {{"anyOf", nlohmann::json::array({std::move(s), {{"type", "null"}}})}}; }

// `required` taken out everywhere below: what an overlay leaves out comes from its base; and
// every key may be null, to remove what the base set.
nlohmann::json without_required(const nlohmann::json& s) {
  if (s.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : s.items()) {
      if (k == "required") continue;
      if (k == "properties" && v.is_object()) {
        out[k] = nlohmann::json::object();
        for (const auto& [name, sub] : v.items()) out[k][name] = or_null(without_required(sub));
      } else if (k == "additionalProperties" && v.is_object()) {
        out[k] = or_null(without_required(v));
      } else {
        out[k] = without_required(v);
      }
    }
    return out;
  }
  if (s.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : s) out.push_back(without_required(v));
    return out;
  }
  return s;
}

// A document with `extends` is an overlay on its base: every key it does write is checked as
// usual, but none is required, since the base (merged before typing) supplies them. Without
// `extends` the document is complete and its required keys must be there.
nlohmann::json overlay_or_complete(const nlohmann::json& complete) {
  return {{"if", {{"type", "object"}, {"required", {"extends"}}}}, {"then", without_required(complete)}, {"else", complete}};
}

}  // namespace

nlohmann::json scenario_schema() {
  using nlohmann::json;
  json s = schema_of<Scenario>();
  // `extends` is consumed before typing, so it only appears in raw files.
  s["properties"]["extends"] = extends_schema();
  s["properties"]["params"] = params_schema();
  // A raw scenario may name its robot file instead of containing it.
  json robot = s["properties"]["robot"];
  robot["properties"]["extends"] = extends_schema();
  robot["properties"]["params"] = params_schema();
  json any = json::array();
  any.push_back(overlay_or_complete(robot));
  any.push_back(json{{"type", "string"}});
  json r = json::object();
  r["anyOf"] = any;
  r["description"] = "a robot file (relative to this file) or a robot description";
  s["properties"]["robot"] = r;
  json out = overlay_or_complete(s);
  out["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  out["title"] = "blaberus scenario";
  out["description"] = "A scenario file. A file with `extends` is an overlay on its base, so it may leave out required keys.";
  return out;
}

nlohmann::json robot_schema() {
  nlohmann::json s = schema_of<RobotConfig>();
  s["properties"]["extends"] = extends_schema();
  s["properties"]["params"] = params_schema();
  nlohmann::json out = overlay_or_complete(s);
  out["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  out["title"] = "blaberus robot file";
  out["description"] = "A robot file. A file with `extends` is an overlay on its base, so it may leave out required keys.";
  return out;
}

nlohmann::json resolved_json(const Scenario& s) { return dump_value(s); }

bool sensors_enabled(const Scenario& s) { return s.dynamics.sensors.enabled.value_or(s.task == TaskKind::Walking || s.task == TaskKind::TensioningReflex); }

SourceLoc source_of(const LoadedScenario& loaded, const std::string& key) {
  const SourceLoc loc = nearest_source(loaded.sources, key);
  return loc.file.empty() ? SourceLoc{loaded.file.string(), 0, 0} : loc;
}

std::filesystem::path path_from_key(const LoadedScenario& loaded, const std::string& key, const std::string& value) {
  const std::filesystem::path p(value);
  if (p.is_absolute()) return p;
  const SourceLoc loc = source_of(loaded, key);
  const std::filesystem::path base = loc.line > 0 && !loc.file.empty() ? std::filesystem::path(loc.file) : loaded.file;
  return base.parent_path() / p;
}

}  // namespace blaberus::dsl
