#include "dsl/resolve.h"

#include <functional>
#include <map>
#include <set>

#include "common/text.h"
#include "dsl/expr.h"
#include "dsl/units.h"

namespace blaberus::dsl {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const SourceLoc& loc, const std::string& path, const std::string& msg, const std::string& hint = {}) {
  throw InputError(loc, path, msg, hint);
}

fs::path canonical_or_self(const fs::path& p) {
  std::error_code ec;
  auto c = fs::weakly_canonical(p, ec);
  return ec ? p : c;
}

// `from` is where the file was named (an extends entry, a robot key), for cycle errors.
Node load_file(const fs::path& file, std::vector<fs::path>& stack, const SourceLoc& from = {});

// A `robot: path.yaml` reference becomes the robot file's tree, resolved relative to `dir`.
void inline_robot_reference(Node& doc, const fs::path& dir, std::vector<fs::path>& stack) {
  Node* robot = doc.find("robot");
  if (!robot || !robot->is_scalar()) return;
  const fs::path ref = dir / robot->scalar;
  std::error_code ec;
  if (!fs::is_regular_file(ref, ec))
    fail(robot->loc, "robot", "robot file '" + robot->scalar + "' not found", "looked for " + ref.string());
  *robot = load_file(ref, stack, robot->loc);
}

Node load_file(const fs::path& file, std::vector<fs::path>& stack, const SourceLoc& from) {
  const fs::path canon = canonical_or_self(file);
  for (const auto& s : stack)
    if (s == canon) {
      std::string chain;
      for (const auto& x : stack) chain += x.filename().string() + " -> ";
      fail(from.line > 0 ? from : SourceLoc{file.string(), 0, 0}, "extends", "cyclic extends: " + chain + file.filename().string());
    }
  if (stack.size() > 32) fail({file.string(), 0, 0}, "extends", "extends chain is deeper than 32 files");
  stack.push_back(canon);

  Node doc = parse_yaml_file(file);
  if (doc.kind == Node::Kind::Null)
    fail({file.string(), 1, 1}, "", "file is empty; a scenario or robot file is a YAML mapping of keys");
  if (!doc.is_map()) fail(doc.loc, "", "the top level must be a mapping of keys, got " + doc.kind_name());

  const fs::path dir = file.parent_path();
  Node merged;
  merged.kind = Node::Kind::Map;
  merged.loc = doc.loc;
  if (const Node* ext = doc.find("extends")) {
    std::vector<const Node*> bases;
    if (ext->is_scalar()) bases.push_back(ext);
    else if (ext->is_seq())
      for (const auto& i : ext->items) bases.push_back(&i);
    else fail(ext->loc, "extends", "expected a file name or a list of file names");
    for (const Node* b : bases) {
      if (!b->is_scalar()) fail(b->loc, "extends", "expected a file name");
      const fs::path ref = dir / b->scalar;
      std::error_code ec;
      if (!fs::is_regular_file(ref, ec)) fail(b->loc, "extends", "file '" + b->scalar + "' not found", "looked for " + ref.string());
      merge_into(merged, load_file(ref, stack, b->loc));
    }
    doc.erase("extends");
  }
  inline_robot_reference(doc, dir, stack);
  merge_into(merged, doc);
  stack.pop_back();
  return merged;
}

void apply_override(Node& root, const Override& o) {
  const SourceLoc loc = o.origin.line > 0 ? o.origin : SourceLoc{"--set " + o.path, 0, 0};
  Node value;
  try {
    value = parse_yaml(o.value, "--set " + o.path);
  } catch (const InputError& e) {
    fail(loc, o.path, "value '" + o.value + "' is not valid YAML");
  }
  auto set_loc = [&](auto& self, Node& n) -> void {
    n.loc = loc;
    for (auto& i : n.items) self(self, i);
    for (auto& [k, v] : n.fields) self(self, v);
    for (auto& kl : n.key_locs) kl = loc;
  };
  set_loc(set_loc, value);
  Node* cur = &root;
  const auto parts = split(o.path, '.');
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& key = parts[i];
    if (key.empty()) fail(loc, o.path, "empty part in key path");
    const bool last = i + 1 == parts.size();
    if (cur->is_seq()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(key);
      } catch (...) {
        fail(loc, o.path, "'" + key + "' indexes a list; expected a number");
      }
      if (idx >= cur->items.size())
        fail(loc, o.path, "index " + key + " is past the end of a list of " + std::to_string(cur->items.size()));
      if (last) cur->items[idx] = value;
      else cur = &cur->items[idx];
      continue;
    }
    if (cur->kind == Node::Kind::Null) cur->kind = Node::Kind::Map;
    if (!cur->is_map()) fail(loc, o.path, "cannot set '" + key + "' inside a single value");
    if (last) {
      if (value.kind == Node::Kind::Null) cur->erase(key);  // --set key=null: as if never set
      else if (Node* existing = cur->find(key); existing && existing->is_map() && value.is_map()) merge_into(*existing, value);
      else cur->set(key, value, loc);
    } else {
      if (!cur->find(key)) {
        Node m;
        m.kind = Node::Kind::Map;
        m.loc = loc;
        cur->set(key, m, loc);
      }
      cur = cur->find(key);
    }
  }
}

// ${name} lookup through the enclosing params blocks, innermost first.
class ParamScope {
 public:
  void push(Node* params) { scopes_.push_back(params); }
  void pop() { scopes_.pop_back(); }
  Node* find(const std::string& name) const {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
      Node* cur = *it;
      for (const auto& part : split(name, '.')) {
        cur = cur && cur->is_map() ? cur->find(part) : nullptr;
      }
      if (cur) return cur;
    }
    return nullptr;
  }

 private:
  std::vector<Node*> scopes_;
};

class Evaluator {
 public:
  void run(Node& n, const std::string& path) {
    Node* params = n.is_map() ? n.find("params") : nullptr;
    if (params) {
      if (!params->is_map()) fail(params->loc, join(path, "params"), "expected a mapping of parameter names to values");
      scope_.push(params);
      // Parameters may be expressions over other parameters, in any order.
      for (auto& [k, v] : params->fields) resolve_node(v, join(join(path, "params"), k));
    }
    if (n.is_map()) {
      for (auto& [k, v] : n.fields)
        if (k != "params") resolve_node(v, join(path, k));
    } else if (n.is_seq()) {
      for (std::size_t i = 0; i < n.items.size(); ++i) resolve_node(n.items[i], path + "[" + std::to_string(i) + "]");
    }
    if (params) scope_.pop();
  }

 private:
  ParamScope scope_;
  std::vector<std::string> active_;  // references being resolved, to catch cycles

  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

  void resolve_node(Node& n, const std::string& path) {
    if (!n.is_scalar()) {
      run(n, path);
      return;
    }
    if (n.quoted || !looks_like_expression(n.scalar)) return;
    if (const std::string ref = sole_reference(n.scalar); !ref.empty()) {
      Node* target = lookup_param(ref, n.loc, path);
      const SourceLoc keep = n.loc;
      n = *target;
      n.loc = keep;
      active_.pop_back();
      return;
    }
    try {
      const Quantity q = evaluate_expression(n.scalar, [&](const std::string& name) { return lookup_quantity(name, n.loc, path); });
      n.scalar = format_si(q);
    } catch (const std::invalid_argument& e) {
      fail(n.loc, path, e.what());
    }
  }

  // The parameter `name`, resolved in place the first time it is referenced, so that every
  // parameter is evaluated once however often it is used (no exponential re-evaluation).
  // Leaves `name` on the active stack; the caller pops it.
  Node* lookup_param(const std::string& name, const SourceLoc& loc, const std::string& path) {
    for (const auto& a : active_)
      if (a == name) fail(loc, path, "parameter '" + name + "' refers to itself (cyclic ${...} references)");
    Node* target = scope_.find(name);
    if (!target) fail(loc, path, "unknown parameter '${" + name + "}'", "define it under a 'params:' block");
    active_.push_back(name);
    if (active_.size() > 256) fail(loc, path, "parameter references nest deeper than 256");
    resolve_node(*target, "params." + name);
    return target;
  }

  Quantity lookup_quantity(const std::string& name, const SourceLoc& loc, const std::string& path) {
    const Node* target = lookup_param(name, loc, path);
    if (!target->is_scalar()) fail(loc, path, "parameter '" + name + "' is " + target->kind_name() + ", not a number");
    Quantity q;
    try {
      q = parse_quantity(target->scalar);
    } catch (const std::invalid_argument& e) {
      fail(target->loc, path, "parameter '" + name + "': " + e.what());
    }
    active_.pop_back();
    return q;
  }
};

}  // namespace

Override parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError({{{"--set " + arg, 0, 0}, "", "expected key.path=value", "for example --set robot.legs.front.coxa_inclination=0deg"}});
  return {trim(arg.substr(0, eq)), arg.substr(eq + 1)};
}

Node load_merged(const fs::path& file) {
  std::vector<fs::path> stack;
  return load_file(file, stack);
}

void evaluate_params(Node& root) { Evaluator{}.run(root, ""); }

Node load_resolved(const fs::path& file, const std::vector<Override>& overrides) {
  Node root = load_merged(file);
  for (const auto& o : overrides) {
    apply_override(root, o);
    // `--set robot=robots/robot3.yaml` swaps the robot file, resolved from the working directory.
    if (o.path == "robot") {
      std::vector<fs::path> stack;
      inline_robot_reference(root, fs::current_path(), stack);
    }
  }
  evaluate_params(root);
  return root;
}

}  // namespace blaberus::dsl
