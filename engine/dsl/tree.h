#pragma once
// The untyped document tree of a scenario: YAML parsed into maps, sequences and scalars, each
// node remembering the file, line and column it came from. extends-merging, params and --set
// overrides work on this tree; the typed Scenario is read from it afterwards.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/errors.h"

namespace blaberus::dsl {

struct NodeField;

struct Node {
  enum class Kind { Null, Scalar, Seq, Map };
  Kind kind = Kind::Null;
  std::string scalar;  // the text of a scalar, as written
  bool quoted = false; // written in quotes: always a string, never a number
  std::vector<Node> items;                          // Seq
  std::vector<NodeField> fields;                    // Map, in file order
  std::vector<SourceLoc> key_locs;                  // Map: where each key was written
  SourceLoc loc;

  bool is_map() const { return kind == Kind::Map; }
  bool is_seq() const { return kind == Kind::Seq; }
  bool is_scalar() const { return kind == Kind::Scalar; }
  const Node* find(std::string_view key) const;
  Node* find(std::string_view key);
  SourceLoc key_loc(std::string_view key) const;
  void set(const std::string& key, Node value, SourceLoc key_loc);
  void erase(std::string_view key);
  std::string kind_name() const;
};

// A key and its value in a mapping (a named struct: std::pair would need Node complete here).
struct NodeField {
  std::string first;
  Node second;
};

// Parses YAML text. `file` names it in locations. Syntax errors, duplicate keys, anchors or
// tags the language does not use, and non-text input become InputError with line:column.
Node parse_yaml(const std::string& text, const std::string& file);
Node parse_yaml_file(const std::filesystem::path& path);

// Deep merge: maps merge key by key, anything else in `overlay` replaces `base`; a key whose
// overlay value is null is removed (how an extending file drops an entry of its base).
void merge_into(Node& base, const Node& overlay);

// The tree as JSON (scalars that read as numbers or booleans become JSON numbers/booleans).
nlohmann::json to_json(const Node& n);

}  // namespace blaberus::dsl
