#include "study/study_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "common/errors.h"
#include "common/hash.h"
#include "dsl/tree.h"

namespace blaberus::study {
namespace fs = std::filesystem;
namespace {

using dsl::Node;

[[noreturn]] void bad(const SourceLoc& loc, const std::string& key, const std::string& what, const std::string& hint = {}) {
  throw InputError(loc, key, what, hint);
}

// The node as --set takes it: flow YAML, scalars as written.
std::string yaml_text(const Node& n) {
  switch (n.kind) {
    case Node::Kind::Null: return "null";
    case Node::Kind::Scalar: {
      if (!n.quoted) return n.scalar;
      std::string q = "\"";
      for (char c : n.scalar) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
      return q + "\"";
    }
    case Node::Kind::Seq: {
      std::string s = "[";
      for (std::size_t i = 0; i < n.items.size(); ++i) s += (i ? ", " : "") + yaml_text(n.items[i]);
      return s + "]";
    }
    case Node::Kind::Map: {
      std::string s = "{";
      for (std::size_t i = 0; i < n.fields.size(); ++i) s += (i ? ", " : "") + n.fields[i].first + ": " + yaml_text(n.fields[i].second);
      return s + "}";
    }
  }
  return "null";
}

void only_keys(const Node& n, const std::string& where, std::initializer_list<const char*> allowed) {
  for (std::size_t i = 0; i < n.fields.size(); ++i) {
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || n.fields[i].first == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) bad(n.key_locs[i], where + "." + n.fields[i].first, "unknown key '" + n.fields[i].first + "'", "expected one of: " + list);
  }
}

const Node& need(const Node& n, const char* key, const std::string& where) {
  const Node* v = n.find(key);
  if (!v) bad(n.loc, where, std::string("missing '") + key + "'");
  return *v;
}

// Ranges and random samples step the number and keep the unit.
std::pair<double, std::string> number_and_unit(const Node& n, const std::string& where) {
  if (!n.is_scalar()) bad(n.loc, where, "expected a number with its unit, e.g. 0.1 s/rad");
  const auto nu = split_number_unit(n.scalar);
  if (!nu) bad(n.loc, where, "'" + n.scalar + "' does not start with a number");
  return {nu->value, nu->unit};
}

std::string with_unit(double v, const std::string& unit) {
  const std::string num = fmt::format("{:.12g}", v);
  return unit.empty() ? num : num + " " + unit;
}

// splitmix64: a stated, portable stream (std's distributions differ between libraries).
struct Stream {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

using Axis = std::vector<std::vector<Setting>>;  // settings of each step along the axis

Axis parse_axis(const Node& a, const std::string& where, std::uint64_t seed, int axis_index) {
  if (!a.is_map()) bad(a.loc, where, "a variation is a map: {key: K, values: [...]}, {key: K, range: {...}}, {keys: [...], values: [...]} or {random: {...}}");
  Axis axis;
  if (const Node* r = a.find("random")) {
    only_keys(a, where, {"random"});
    only_keys(*r, where + ".random", {"samples", "keys"});
    const Node& samples = need(*r, "samples", where + ".random");
    const auto [n, unit] = number_and_unit(samples, where + ".random.samples");
    if (!unit.empty() || n < 1 || n != std::floor(n) || n > 100000) bad(samples.loc, where + ".random.samples", "samples is a whole number from 1");
    const Node& keys = need(*r, "keys", where + ".random");
    if (!keys.is_map() || keys.fields.empty()) bad(keys.loc, where + ".random.keys", "keys is a map of key path: {min: X, max: Y}");
    Stream rng{seed ^ (0x5bd1e995ull * static_cast<std::uint64_t>(axis_index + 1))};
    axis.resize(static_cast<std::size_t>(n));
    for (auto& step : axis)
      for (std::size_t k = 0; k < keys.fields.size(); ++k) {
        const auto& [key, range] = keys.fields[k];
        const std::string w = where + ".random.keys." + key;
        if (!range.is_map()) bad(range.loc, w, "expected {min: X, max: Y}");
        only_keys(range, w, {"min", "max"});
        const auto [lo, lo_unit] = number_and_unit(need(range, "min", w), w + ".min");
        const auto [hi, hi_unit] = number_and_unit(need(range, "max", w), w + ".max");
        if (lo_unit != hi_unit) bad(range.loc, w, "min and max are written in different units ('" + lo_unit + "', '" + hi_unit + "')");
        if (!(hi > lo)) bad(range.loc, w, "max must be above min");
        step.push_back({key, with_unit(lo + (hi - lo) * rng.uniform(), lo_unit), range.loc});
      }
    return axis;
  }
  only_keys(a, where, {"key", "keys", "values", "range"});
  std::vector<std::string> keys;
  std::vector<SourceLoc> key_locs;
  if (const Node* k = a.find("key")) {
    if (!k->is_scalar() || k->scalar.empty()) bad(k->loc, where + ".key", "key is a key path such as joint_control.gains.kp");
    keys.push_back(k->scalar);
  } else if (const Node* ks = a.find("keys")) {
    if (!ks->is_seq() || ks->items.empty()) bad(ks->loc, where + ".keys", "keys is a list of key paths set together");
    for (const auto& k : ks->items) {
      if (!k.is_scalar() || k.scalar.empty()) bad(k.loc, where + ".keys", "a key path such as joint_control.gains.kp");
      keys.push_back(k.scalar);
    }
  } else {
    bad(a.loc, where, "a variation names its key (key: K) or keys (keys: [K1, K2])");
  }
  if (const Node* range = a.find("range")) {
    if (keys.size() != 1) bad(range->loc, where + ".range", "a range steps one key");
    if (a.find("values")) bad(range->loc, where, "give values or a range, not both");
    only_keys(*range, where + ".range", {"from", "to", "step"});
    const auto [from, u0] = number_and_unit(need(*range, "from", where + ".range"), where + ".range.from");
    const auto [to, u1] = number_and_unit(need(*range, "to", where + ".range"), where + ".range.to");
    const auto [step, u2] = number_and_unit(need(*range, "step", where + ".range"), where + ".range.step");
    if (u0 != u1 || u0 != u2) bad(range->loc, where + ".range", "from, to and step are written in different units", "write all three in one unit");
    if (!(step > 0) || to < from) bad(range->loc, where + ".range", "the range is empty (from above to, or a step that is not positive)");
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > 100000) bad(range->loc, where + ".range", fmt::format("the range has {:.0f} values", count));
    for (int i = 0; i < static_cast<int>(count); ++i) axis.push_back({{keys[0], with_unit(from + i * step, u0), range->loc}});
    return axis;
  }
  const Node& values = need(a, "values", where);
  if (!values.is_seq() || values.items.empty()) bad(values.loc, where + ".values", "values is a non-empty list");
  for (const auto& v : values.items) {
    std::vector<Setting> step;
    if (keys.size() == 1) {
      step.push_back({keys[0], yaml_text(v), v.loc});
    } else {
      if (!v.is_seq() || v.items.size() != keys.size())
        bad(v.loc, where + ".values", fmt::format("each value sets the {} keys together: a list of {}", keys.size(), keys.size()));
      for (std::size_t k = 0; k < keys.size(); ++k) step.push_back({keys[k], yaml_text(v.items[k]), v.items[k].loc});
    }
    axis.push_back(std::move(step));
  }
  return axis;
}

std::string variant_id(const std::vector<Setting>& settings) {
  Fnv1a64 h;
  for (const auto& s : settings) h.add(s.key + "=" + s.value + "\n");
  return h.hex();
}

}  // namespace

std::optional<NumberAndUnit> split_number_unit(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v)) return std::nullopt;
  std::string unit(end);
  while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
  return NumberAndUnit{v, unit};
}

bool is_study_file(const fs::path& file) {
  try {
    const Node tree = dsl::parse_yaml_file(file);
    const Node* task = tree.is_map() ? tree.find("task") : nullptr;
    return task && task->is_scalar() && task->scalar == "study";
  } catch (const std::exception&) {
    return false;
  }
}

StudyPlan load_study(const fs::path& file, const StudyTweaks& tweaks) {
  const Node root = dsl::parse_yaml_file(file);
  if (!root.is_map()) bad(root.loc, "", "a study file is a map with schema_version, task: study and study: {...}");
  only_keys(root, "", {"schema_version", "name", "description", "task", "seed", "study"});
  const Node& version = need(root, "schema_version", "schema_version");
  if (!version.is_scalar() || version.scalar != "1") bad(version.loc, "schema_version", "this engine reads schema_version 1");
  StudyPlan plan;
  plan.file = file;
  plan.name = root.find("name") ? root.find("name")->scalar : file.stem().string();
  if (const Node* d = root.find("description")) plan.description = d->scalar;
  if (const Node* s = root.find("seed")) {
    const auto [v, unit] = number_and_unit(*s, "seed");
    if (!unit.empty() || v < 0 || v != std::floor(v) || v > 9.0e15) bad(s->loc, "seed", "seed is a whole number");
    plan.seed = static_cast<std::uint64_t>(v);
  }
  const Node& st = need(root, "study", "study");
  if (!st.is_map()) bad(st.loc, "study", "study is a map: base, set, vary, combine, metrics, figures, max_variants");
  only_keys(st, "study", {"base", "set", "vary", "combine", "metrics", "figures", "max_variants"});

  const Node& base = need(st, "base", "study");
  if (!base.is_scalar() || base.scalar.empty()) bad(base.loc, "study.base", "base is the scenario file every variant starts from");
  plan.base = fs::absolute(file.parent_path() / base.scalar).lexically_normal();
  if (!fs::is_regular_file(plan.base)) bad(base.loc, "study.base", "no scenario file '" + plan.base.string() + "'");
  if (is_study_file(plan.base)) bad(base.loc, "study.base", "the base is itself a study", "a study varies one scenario");

  // A `robot:` value names a robot file, a `walking.initial.pose` value a pose file: resolved from
  // the study file, as its own keys are (a variant's `--set` has no file to be relative to, so
  // it would otherwise resolve from the base scenario).
  auto settle_paths = [&](Setting& s) {
    const bool file_key = s.key == "robot" || s.key == "walking.initial.pose";
    if (file_key && !s.value.empty() && s.value.front() != '{') s.value = fs::absolute(file.parent_path() / s.value).lexically_normal().string();
  };
  if (const Node* set = st.find("set")) {
    if (!set->is_map()) bad(set->loc, "study.set", "set is a map of key path: value, applied to every variant");
    for (std::size_t i = 0; i < set->fields.size(); ++i) {
      Setting s{set->fields[i].first, yaml_text(set->fields[i].second), set->fields[i].second.loc};
      settle_paths(s);
      plan.seed_swept = plan.seed_swept || s.key == "seed";
      plan.common.push_back(std::move(s));
    }
  }
  for (const auto& o : tweaks.set) {
    Setting s{o.path, o.value, o.origin.line > 0 ? o.origin : SourceLoc{"--set", 0, 0}};
    plan.seed_swept = plan.seed_swept || s.key == "seed";
    plan.common.push_back(std::move(s));
  }
  if (const Node* m = st.find("metrics")) {
    if (!m->is_seq()) bad(m->loc, "study.metrics", "metrics is a list of metric names as in a run's metrics.json");
    for (std::size_t i = 0; i < m->items.size(); ++i) {
      const auto& x = m->items[i];
      // `[a, b: c]` is a map inside the list: a metric name with ": " in it needs quotes.
      if (!x.is_scalar() || x.scalar.empty())
        bad(x.loc, fmt::format("study.metrics[{}]", i), "a metric is a name as in a run's metrics.json (quote a name that holds ': ')");
      plan.metrics.push_back(x.scalar);
    }
  }
  if (const Node* mv = st.find("max_variants")) {
    const auto [v, unit] = number_and_unit(*mv, "study.max_variants");
    if (!unit.empty() || v < 1 || v != std::floor(v) || v > 1e6) bad(mv->loc, "study.max_variants", "a whole number from 1");
    plan.max_variants = static_cast<int>(v);
    plan.limit_loc = mv->loc;
  }
  bool zip = false;
  if (const Node* c = st.find("combine")) {
    if (!c->is_scalar() || (c->scalar != "grid" && c->scalar != "zip")) bad(c->loc, "study.combine", "combine is grid or zip");
    zip = c->scalar == "zip";
  }

  std::vector<Axis> axes;
  if (const Node* vary = st.find("vary")) {
    if (plan.limit_loc.line == 0) plan.limit_loc = vary->loc;
    if (!vary->is_seq()) bad(vary->loc, "study.vary", "vary is a list of variations");
    for (std::size_t i = 0; i < vary->items.size(); ++i) axes.push_back(parse_axis(vary->items[i], fmt::format("study.vary[{}]", i), plan.seed, static_cast<int>(i)));
  }
  std::set<std::string> seen;
  for (const auto& axis : axes)
    for (const auto& s : axis.front())
      if (seen.insert(s.key).second) plan.swept_keys.push_back(s.key);
      else bad(s.loc, s.key, "the key '" + s.key + "' is varied twice");
  for (const auto& k : plan.swept_keys) plan.seed_swept = plan.seed_swept || k == "seed";
  if (const Node* f = st.find("figures")) {
    if (!f->is_map()) bad(f->loc, "study.figures", "figures is a map: {x: [swept keys]}");
    only_keys(*f, "study.figures", {"x"});
    if (const Node* x = f->find("x")) {
      const std::vector<Node> one{*x};
      for (const auto& k : x->is_seq() ? x->items : one) {
        if (!k.is_scalar() || k.scalar.empty()) bad(k.loc, "study.figures.x", "x is a list of swept keys");
        if (std::find(plan.swept_keys.begin(), plan.swept_keys.end(), k.scalar) == plan.swept_keys.end())
          bad(k.loc, "study.figures.x", "'" + k.scalar + "' is not a swept key", "the swept keys are the vary axes' keys");
        if (std::find(plan.figure_x.begin(), plan.figure_x.end(), k.scalar) != plan.figure_x.end())
          bad(k.loc, "study.figures.x", "'" + k.scalar + "' is named twice");
        plan.figure_x.push_back(k.scalar);
      }
    }
  }

  std::vector<std::vector<Setting>> combos;
  if (axes.empty()) {
    combos.emplace_back();
  } else if (zip) {
    for (const auto& axis : axes)
      if (axis.size() != axes.front().size())
        bad(st.find("combine")->loc, "study.combine", fmt::format("zip needs axes of one length; they have {} and {}", axes.front().size(), axis.size()));
    for (std::size_t i = 0; i < axes.front().size(); ++i) {
      combos.emplace_back();
      for (const auto& axis : axes) combos.back().insert(combos.back().end(), axis[i].begin(), axis[i].end());
    }
  } else {
    double total = 1;
    for (const auto& axis : axes) total *= static_cast<double>(axis.size());
    if (total > 1e6) bad(st.loc, "study.vary", fmt::format("the grid has {:.0f} variants", total));
    combos.emplace_back();
    for (const auto& axis : axes) {
      std::vector<std::vector<Setting>> next;
      for (const auto& c : combos)
        for (const auto& step : axis) {
          next.push_back(c);
          next.back().insert(next.back().end(), step.begin(), step.end());
        }
      combos = std::move(next);
    }
  }
  if (!tweaks.only.empty()) {
    std::vector<std::vector<Setting>> kept;
    for (int i : tweaks.only) {
      if (i < 0 || i >= static_cast<int>(combos.size()))
        throw InputError(SourceLoc{"--variants", 0, 0}, "", fmt::format("the study has no variant {} (it has 0..{})", i, combos.size() - 1));
      kept.push_back(combos[static_cast<std::size_t>(i)]);
    }
    combos = std::move(kept);
  }
  Fnv1a64 fp;
  fp.add(plan.base.string());
  for (const auto& c : plan.common) fp.add(c.key + "=" + c.value + "\n");
  std::set<std::string> ids;
  for (auto& settings : combos) {
    for (auto& s : settings) settle_paths(s);
    Variant v;
    v.index = static_cast<int>(plan.variants.size());
    v.id = variant_id(settings);
    if (!ids.insert(v.id).second) bad(st.loc, "study.vary", "two variants set the same values (variant " + std::to_string(v.index) + ")");
    Fnv1a64 sh;
    sh.add(std::to_string(plan.seed) + "/" + v.id);
    v.seed = sh.value() >> 12;  // fits a double exactly, as a scenario seed is read
    v.settings = std::move(settings);
    fp.add(v.id);
    plan.variants.push_back(std::move(v));
  }
  plan.fingerprint = fp.hex();
  return plan;
}

std::vector<dsl::Override> overrides_of(const StudyPlan& plan, const Variant& v) {
  std::vector<dsl::Override> o;
  for (const auto& s : plan.common) o.push_back({s.key, s.value, s.loc});
  for (const auto& s : v.settings) o.push_back({s.key, s.value, s.loc});
  if (!plan.seed_swept) o.push_back({"seed", std::to_string(v.seed), {}});
  return o;
}

void validate_variants(const StudyPlan& plan, const std::function<void(const dsl::LoadedScenario&)>& check) {
  std::vector<Diagnostic> diags;
  for (const auto& v : plan.variants) {
    try {
      check(dsl::load_scenario(plan.base, overrides_of(plan, v)));
    } catch (const InputError& e) {
      std::string which;
      for (const auto& s : v.settings) which += (which.empty() ? "" : ", ") + s.key + " = " + s.value;
      for (auto d : e.diagnostics()) {
        d.message = fmt::format("variant {} ({}): {}", v.index, which.empty() ? "the base" : which, d.message);
        diags.push_back(std::move(d));
      }
    }
    if (diags.size() > 50) break;  // enough to fix before trying again
  }
  if (!diags.empty()) throw InputError(std::move(diags));
}

}  // namespace blaberus::study
