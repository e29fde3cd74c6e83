#pragma once
// One `visit` per config struct serves parsing (with file:line:col errors), the JSON Schema,
// and the resolved dump in the manifest: there is never a second hand-written list of keys.
//
//   struct GaitConfig {
//     Time period = seconds(1.2);
//     template <class A> void visit(A& a) { a.field("period", period, "cycle period", {.min = "1 ms"}); }
//   };
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "common/text.h"
#include "dsl/quantity_types.h"
#include "dsl/tree.h"

namespace blaberus::dsl {

struct FieldOpts {
  bool required = false;
  const char* min = nullptr;  // a quantity in the field's units, e.g. "0 s"; inclusive
  const char* max = nullptr;
};

// Enums are read by name: specialise EnumNames<E> with `static constexpr std::array names`.
template <class E>
struct EnumNames;

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires { EnumNames<E>::names; };

template <class E>
  requires NamedEnum<E>
const char* enum_name(E e) {
  for (const auto& [v, n] : EnumNames<E>::names)
    if (v == e) return n;
  return "?";
}

template <class E>
  requires NamedEnum<E>
std::string enum_choices() {
  std::string s;
  for (const auto& [v, n] : EnumNames<E>::names) s += (s.empty() ? "" : " | ") + std::string(n);
  return s;
}

template <class T> struct is_q : std::false_type {};
template <Dim D> struct is_q<Q<D>> : std::true_type {};
template <class T> struct is_vector : std::false_type {};
template <class T> struct is_vector<std::vector<T>> : std::true_type {};
template <class T> struct is_array : std::false_type {};
template <class T, std::size_t N> struct is_array<std::array<T, N>> : std::true_type {};
template <class T> struct is_map : std::false_type {};
template <class T> struct is_map<std::map<std::string, T>> : std::true_type {};
template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};

// Where each resolved value came from, by key path; compile steps use it to point at the file.
using SourceMap = std::map<std::string, SourceLoc>;

// Where `path` was written, or the nearest enclosing key that was ("a.b[2].c" -> "a.b[2]" ->
// "a.b" -> "a"); an empty location if none was.
inline SourceLoc nearest_source(const SourceMap& sources, const std::string& path) {
  std::string p = path;
  while (!p.empty()) {
    if (auto it = sources.find(p); it != sources.end()) return it->second;
    const auto cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p = p.substr(0, cut);
  }
  return {};
}

struct ParseContext {
  std::vector<Diagnostic> diags;
  SourceMap sources;
  void error(const SourceLoc& loc, const std::string& path, std::string msg, std::string hint = {}) {
    diags.push_back({loc, path, std::move(msg), std::move(hint)});
  }
};

inline std::string join_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

// ---------------------------------------------------------------------------------------------
// Parsing
class ParseArchive;

template <class T>
void read_value(const Node& n, T& out, const std::string& path, ParseContext& ctx, const FieldOpts& o);

class ParseArchive {
 public:
  ParseArchive(const Node& node, std::string path, ParseContext& ctx) : node_(node), path_(std::move(path)), ctx_(ctx) {}

  template <class T>
  void field(const char* key, T& value, const char* /*doc*/, FieldOpts o = {}) {
    known_.emplace_back(key);
    const std::string p = join_path(path_, key);
    const Node* n = node_.find(key);
    if (!n) {
      if (o.required) ctx_.error(node_.loc, p, "required key is missing");
      return;
    }
    ctx_.sources[p] = n->loc;
    read_value(*n, value, p, ctx_, o);
  }

  // Keys the struct handles itself (e.g. `extends`, consumed before typed parsing).
  void ignore(const char* key) { known_.emplace_back(key); }

  void finish() {
    for (std::size_t i = 0; i < node_.fields.size(); ++i) {
      const std::string& k = node_.fields[i].first;
      bool ok = false;
      for (const auto& kn : known_) ok = ok || kn == k;
      if (ok) continue;
      const std::string near = closest_match(k, known_);
      std::string known_list;
      for (const auto& kn : known_) known_list += (known_list.empty() ? "" : ", ") + kn;
      ctx_.error(node_.key_loc(k), join_path(path_, k), "unknown key",
                 near.empty() ? "known keys here: " + known_list : "did you mean '" + near + "'?");
    }
  }

 private:
  const Node& node_;
  std::string path_;
  ParseContext& ctx_;
  std::vector<std::string> known_;
};

std::optional<Quantity> read_quantity(const Node& n, const std::string& path, ParseContext& ctx, const Dim& want,
                                      const FieldOpts& o);

template <class T>
void read_value(const Node& n, T& out, const std::string& path, ParseContext& ctx, const FieldOpts& o) {
  auto expect_scalar = [&](const char* what) {
    if (n.is_scalar()) return true;
    ctx.error(n.loc, path, std::string("expected ") + what + ", got " + n.kind_name());
    return false;
  };
  if constexpr (std::is_same_v<T, bool>) {
    if (!expect_scalar("true or false")) return;
    if (n.scalar == "true") out = true;
    else if (n.scalar == "false") out = false;
    else ctx.error(n.loc, path, "expected true or false, got '" + n.scalar + "'");
  } else if constexpr (std::is_integral_v<T>) {
    if (!expect_scalar("a whole number")) return;
    T v{};
    const char* b = n.scalar.data();
    const char* e = b + n.scalar.size();
    auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc{} || p != e) {
      ctx.error(n.loc, path, "expected a whole number, got '" + n.scalar + "'");
      return;
    }
    if (o.min && v < static_cast<T>(std::stoll(o.min))) ctx.error(n.loc, path, "value " + n.scalar + " is below the minimum " + o.min);
    else if (o.max && v > static_cast<T>(std::stoll(o.max))) ctx.error(n.loc, path, "value " + n.scalar + " is above the maximum " + o.max);
    else out = v;
  } else if constexpr (std::is_same_v<T, double>) {
    if (auto q = read_quantity(n, path, ctx, dims::None, o)) out = q->si;
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!expect_scalar("a text value")) return;
    out = n.scalar;
  } else if constexpr (NamedEnum<T>) {
    if (!expect_scalar(("one of " + enum_choices<T>()).c_str())) return;
    std::vector<std::string> names;
    for (const auto& [v, name] : EnumNames<T>::names) {
      if (n.scalar == name) {
        out = v;
        return;
      }
      names.emplace_back(name);
    }
    const std::string near = closest_match(n.scalar, names);
    ctx.error(n.loc, path, "'" + n.scalar + "' is not one of " + enum_choices<T>(),
              near.empty() ? std::string{} : "did you mean '" + near + "'?");
  } else if constexpr (is_q<T>::value) {
    if (auto q = read_quantity(n, path, ctx, T::dim, o)) out.si = q->si;
  } else if constexpr (is_optional<T>::value) {
    if (n.kind == Node::Kind::Null) {
      out.reset();
      return;
    }
    typename T::value_type v{};
    if (out) v = *out;
    const std::size_t before = ctx.diags.size();
    read_value(n, v, path, ctx, o);
    if (ctx.diags.size() == before) out = std::move(v);
  } else if constexpr (is_vector<T>::value || is_array<T>::value) {
    using E = typename T::value_type;
    // {unit: deg, values: [0, 8, 16]}: a list of quantities with one unit.
    if constexpr (is_q<E>::value) {
      if (n.is_map()) {
        const Node* unit = n.find("unit");
        const Node* values = n.find("values");
        bool shape_ok = unit && values && unit->is_scalar() && values->is_seq() && n.fields.size() == 2;
        if (!shape_ok) {
          ctx.error(n.loc, path, "expected a list, or {unit: ..., values: [...]}");
          return;
        }
        Node expanded;
        expanded.kind = Node::Kind::Seq;
        expanded.loc = n.loc;
        for (const auto& item : values->items) {
          Node s = item;
          if (s.is_scalar()) s.scalar += " " + unit->scalar;
          expanded.items.push_back(std::move(s));
        }
        read_value(expanded, out, path, ctx, o);
        return;
      }
    }
    if (!n.is_seq()) {
      ctx.error(n.loc, path, "expected a list, got " + n.kind_name());
      return;
    }
    for (std::size_t i = 0; i < n.items.size(); ++i) ctx.sources[path + "[" + std::to_string(i) + "]"] = n.items[i].loc;
    if constexpr (is_array<T>::value) {
      if (n.items.size() != std::tuple_size_v<T>) {
        ctx.error(n.loc, path, "expected a list of " + std::to_string(std::tuple_size_v<T>) + " values, got " +
                                   std::to_string(n.items.size()));
        return;
      }
      for (std::size_t i = 0; i < n.items.size(); ++i)
        read_value(n.items[i], out[i], path + "[" + std::to_string(i) + "]", ctx, o);
    } else {
      out.clear();
      out.resize(n.items.size());
      for (std::size_t i = 0; i < n.items.size(); ++i)
        read_value(n.items[i], out[i], path + "[" + std::to_string(i) + "]", ctx, o);
    }
  } else if constexpr (is_map<T>::value) {
    if (!n.is_map()) {
      ctx.error(n.loc, path, "expected a mapping of names to values, got " + n.kind_name());
      return;
    }
    out.clear();
    for (const auto& [k, v] : n.fields) {
      const std::string p = join_path(path, k);
      ctx.sources[p] = v.loc;
      read_value(v, out[k], p, ctx, o);
    }
  } else {
    if (!n.is_map()) {
      ctx.error(n.loc, path, "expected a mapping, got " + n.kind_name());
      return;
    }
    ParseArchive a(n, path, ctx);
    out.visit(a);
    a.finish();
  }
}

// ---------------------------------------------------------------------------------------------
// Dumping (resolved scenario as JSON, defaults included)
class DumpArchive;
template <class T>
nlohmann::json dump_value(const T& v);

class DumpArchive {
 public:
  nlohmann::json out = nlohmann::json::object();
  template <class T>
  void field(const char* key, T& value, const char*, FieldOpts = {}) {
    if constexpr (is_optional<std::remove_const_t<T>>::value) {
      if (!value) return;
    }
    out[key] = dump_value(value);
  }
  void ignore(const char*) {}
};

template <class T>
nlohmann::json dump_value(const T& v) {
  if constexpr (std::is_same_v<T, bool> || std::is_integral_v<T> || std::is_same_v<T, double> ||
                std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (NamedEnum<T>) {
    return enum_name(v);
  } else if constexpr (is_q<T>::value) {
    return format_si({v.si, T::dim});
  } else if constexpr (is_optional<T>::value) {
    return v ? dump_value(*v) : nlohmann::json(nullptr);
  } else if constexpr (is_vector<T>::value || is_array<T>::value) {
    auto a = nlohmann::json::array();
    for (const auto& e : v) a.push_back(dump_value(e));
    return a;
  } else if constexpr (is_map<T>::value) {
    auto o = nlohmann::json::object();
    for (const auto& [k, e] : v) o[k] = dump_value(e);
    return o;
  } else {
    DumpArchive a;
    const_cast<T&>(v).visit(a);  // visit is read-only for DumpArchive
    return a.out;
  }
}

// ---------------------------------------------------------------------------------------------
// JSON Schema (draft 2020-12), so editors can complete and check scenario files.
class SchemaArchive;
template <class T>
nlohmann::json schema_of();
nlohmann::json quantity_schema(const Dim& d);

class SchemaArchive {
 public:
  nlohmann::json props = nlohmann::json::object();
  nlohmann::json required = nlohmann::json::array();
  template <class T>
  void field(const char* key, T&, const char* doc, FieldOpts o = {}) {
    auto s = schema_of<T>();
    std::string d = doc;
    if (o.min || o.max) {
      // The bounds read() enforces, for editors and readers (JSON Schema cannot compare "5 in").
      s["x-range"] = {o.min ? nlohmann::json(o.min) : nlohmann::json(nullptr), o.max ? nlohmann::json(o.max) : nlohmann::json(nullptr)};
      d += std::string(" (range: ") + (o.min ? o.min : "") + " .. " + (o.max ? o.max : "") + ")";
    }
    s["description"] = d;
    props[key] = s;
    if (o.required) required.push_back(key);
  }
  void ignore(const char* key) { props[key] = nlohmann::json::object(); }
};

template <class T>
nlohmann::json schema_of() {
  using nlohmann::json;
  // Any value may instead be a ${...} expression, resolved before typing.
  const json expr = {{"type", "string"}, {"pattern", "\\$\\{|^\\s*\\(|^\\s*[-+.0-9][^\\s]*.*\\s[-+*/]\\s"}};
  if constexpr (std::is_same_v<T, bool>) {
    return {{"anyOf", {{{"type", "boolean"}}, expr}}};
  } else if constexpr (std::is_integral_v<T>) {
    return {{"anyOf", {{{"type", "integer"}}, expr}}};
  } else if constexpr (std::is_same_v<T, double>) {
    return {{"anyOf", {{{"type", "number"}}, quantity_schema(dims::None), expr}}};
  } else if constexpr (std::is_same_v<T, std::string>) {
    return {{"type", "string"}};
  } else if constexpr (NamedEnum<T>) {
    json e = json::array();
    for (const auto& [v, n] : EnumNames<T>::names) e.push_back(n);
    return {{"anyOf", {{{"enum", e}}, expr}}};
  } else if constexpr (is_q<T>::value) {
    return quantity_schema(T::dim);
  } else if constexpr (is_optional<T>::value) {
    return {{"anyOf", {schema_of<typename T::value_type>(), {{"type", "null"}}}}};
  } else if constexpr (is_vector<T>::value || is_array<T>::value) {
    using E = typename T::value_type;
    json list = {{"type", "array"}, {"items", schema_of<E>()}};
    if constexpr (is_array<T>::value) {
      list["minItems"] = std::tuple_size_v<T>;
      list["maxItems"] = std::tuple_size_v<T>;
    }
    if constexpr (is_q<E>::value) {
      json compact = {{"type", "object"},
                      {"properties", {{"unit", {{"type", "string"}}}, {"values", {{"type", "array"}, {"items", {{"type", "number"}}}}}}},
                      {"required", {"unit", "values"}},
                      {"additionalProperties", false}};
      return {{"anyOf", {list, compact, expr}}};
    }
    return {{"anyOf", {list, expr}}};
  } else if constexpr (is_map<T>::value) {
    return {{"type", "object"}, {"additionalProperties", schema_of<typename T::mapped_type>()}};
  } else {
    SchemaArchive a;
    T probe{};
    probe.visit(a);
    json s = {{"type", "object"}, {"properties", a.props}, {"additionalProperties", false}};
    if (!a.required.empty()) s["required"] = a.required;
    return s;
  }
}

}  // namespace blaberus::dsl
