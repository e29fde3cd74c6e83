#include "dsl/tree.h"

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

namespace blaberus::dsl {

const Node* Node::find(std::string_view key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return &v;
  return nullptr;
}

Node* Node::find(std::string_view key) {
  for (auto& [k, v] : fields)
    if (k == key) return &v;
  return nullptr;
}

SourceLoc Node::key_loc(std::string_view key) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].first == key) return i < key_locs.size() ? key_locs[i] : fields[i].second.loc;
  return loc;
}

void Node::set(const std::string& key, Node value, SourceLoc kloc) {
  kind = Kind::Map;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].first == key) {
      fields[i].second = std::move(value);
      if (i < key_locs.size()) key_locs[i] = std::move(kloc);
      return;
    }
  }
  fields.push_back(NodeField{key, std::move(value)});
  key_locs.push_back(std::move(kloc));
}

void Node::erase(std::string_view key) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].first == key) {
      fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(i));
      if (i < key_locs.size()) key_locs.erase(key_locs.begin() + static_cast<std::ptrdiff_t>(i));
      return;
    }
  }
}

std::string Node::kind_name() const {
  switch (kind) {
    case Kind::Null: return "nothing";
    case Kind::Scalar: return "a single value";
    case Kind::Seq: return "a list";
    case Kind::Map: return "a mapping";
  }
  return "?";
}

namespace {

SourceLoc loc_of(const YAML::Mark& m, const std::string& file) {
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

// Aliases can make a small file expand into a huge tree ("billion laughs"), so the number of
// nodes is bounded as well as the depth.
constexpr std::size_t kMaxNodes = 500'000;  // a robot file has about 2,000

Node convert(const YAML::Node& y, const std::string& file, std::vector<Diagnostic>& diags, int depth,
             std::size_t& nodes) {
  Node n;
  n.loc = loc_of(y.Mark(), file);
  if (depth > 64) {
    diags.push_back({n.loc, "", "nesting is deeper than 64 levels", ""});
    return n;
  }
  if (++nodes > kMaxNodes) {
    if (nodes == kMaxNodes + 1)
      diags.push_back({n.loc, "", "document expands to more than 500,000 nodes (aliases?)", ""});
    return n;
  }
  if (y.Tag() != "?" && y.Tag() != "!" && !y.Tag().empty() && y.Tag().rfind("tag:yaml.org", 0) != 0)
    diags.push_back({n.loc, "", "YAML tag '" + y.Tag() + "' is not part of the scenario language", ""});
  switch (y.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      n.kind = Node::Kind::Null;
      break;
    case YAML::NodeType::Scalar:
      n.kind = Node::Kind::Scalar;
      n.scalar = y.Scalar();
      n.quoted = y.Tag() == "!";
      break;
    case YAML::NodeType::Sequence:
      n.kind = Node::Kind::Seq;
      for (const auto& item : y) n.items.push_back(convert(item, file, diags, depth + 1, nodes));
      break;
    case YAML::NodeType::Map:
      n.kind = Node::Kind::Map;
      for (const auto& kv : y) {
        const SourceLoc kl = loc_of(kv.first.Mark(), file);
        if (!kv.first.IsScalar()) {
          diags.push_back({kl, "", "a key must be a plain name, not " +
                                       std::string(kv.first.IsMap() ? "a mapping" : "a list"), ""});
          continue;
        }
        const std::string key = kv.first.Scalar();
        if (n.find(key)) {
          diags.push_back({kl, key, "key is given twice in the same mapping",
                           "first at line " + std::to_string(n.key_loc(key).line)});
          continue;
        }
        n.fields.push_back(NodeField{key, convert(kv.second, file, diags, depth + 1, nodes)});
        n.key_locs.push_back(kl);
      }
      break;
  }
  return n;
}

}  // namespace

// Where the first byte that is not UTF-8 sits (line, column), or {0, 0} if all of it is.
std::pair<int, int> first_invalid_utf8(const std::string& t) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < t.size();) {
    const auto c = static_cast<unsigned char>(t[i]);
    std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (n == 0 || i + n > t.size()) return {line, col};
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(t[i + k]) >> 6) != 0x2) return {line, col};
    // Overlong forms and surrogates are not text either.
    const unsigned cp = n == 1 ? c : n == 2 ? ((c & 0x1fu) << 6) | (t[i + 1] & 0x3f)
                                 : n == 3 ? ((c & 0x0fu) << 12) | ((t[i + 1] & 0x3fu) << 6) | (t[i + 2] & 0x3f)
                                          : ((c & 0x07u) << 18) | ((t[i + 1] & 0x3fu) << 12) | ((t[i + 2] & 0x3fu) << 6) | (t[i + 3] & 0x3f);
    if ((n == 2 && cp < 0x80) || (n == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)))
      return {line, col};
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    i += n;
  }
  return {0, 0};
}

Node parse_yaml(const std::string& text, const std::string& file) {
  if (text.find('\0') != std::string::npos)
    throw InputError({{{file, 0, 0}, "", "file contains NUL bytes; a scenario file is YAML text", ""}});
  if (const auto [l, c] = first_invalid_utf8(text); l > 0)
    throw InputError({{{file, l, c}, "", "file is not UTF-8 text (invalid byte sequence here)", "save it as UTF-8"}});
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own guard (about 2000 levels) says only "bad file"; name the limit instead.
    throw InputError({{loc_of(e.mark, file), "", "nesting is deeper than 64 levels", "a scenario needs a few levels; check for runaway brackets"}});
  } catch (const YAML::Exception& e) {
    throw InputError({{loc_of(e.mark, file), "", "YAML syntax error: " + e.msg, ""}});
  }
  std::vector<Diagnostic> diags;
  std::size_t nodes = 0;
  Node n = convert(root, file, diags, 0, nodes);
  if (n.kind == Node::Kind::Null && n.loc.line == 0) n.loc = {file, 1, 1};
  if (!diags.empty()) throw InputError(std::move(diags));
  return n;
}

Node parse_yaml_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError({{{path.string(), 0, 0}, "", std::filesystem::exists(path, ec) ? "is not a regular file" : "file not found", ""}});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{{path.string(), 0, 0}, "", "cannot be read", ""}});
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_yaml(ss.str(), path.string());
}

void merge_into(Node& base, const Node& overlay) {
  if (base.is_map() && overlay.is_map()) {
    for (std::size_t i = 0; i < overlay.fields.size(); ++i) {
      const auto& [k, v] = overlay.fields[i];
      // `key: null` over a base removes the key: the value is as if the base never set it.
      if (v.kind == Node::Kind::Null) {
        base.erase(k);
        continue;
      }
      if (Node* b = base.find(k)) {
        merge_into(*b, v);
      } else {
        base.set(k, v, i < overlay.key_locs.size() ? overlay.key_locs[i] : v.loc);
      }
    }
    return;
  }
  base = overlay;
}

nlohmann::json to_json(const Node& n) {
  switch (n.kind) {
    case Node::Kind::Null: return nullptr;
    case Node::Kind::Scalar: {
      if (!n.quoted) {
        if (n.scalar == "true") return true;
        if (n.scalar == "false") return false;
        double v = 0;
        const char* end = n.scalar.data() + n.scalar.size();
        auto [p, ec] = std::from_chars(n.scalar.data(), end, v);
        if (ec == std::errc{} && p == end) return v;
      }
      return n.scalar;
    }
    case Node::Kind::Seq: {
      auto a = nlohmann::json::array();
      for (const auto& i : n.items) a.push_back(to_json(i));
      return a;
    }
    case Node::Kind::Map: {
      auto o = nlohmann::json::object();
      for (const auto& [k, v] : n.fields) o[k] = to_json(v);
      return o;
    }
  }
  return nullptr;
}

}  // namespace blaberus::dsl
