#include "dsl/expr.h"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include "common/text.h"

namespace blaberus::dsl {

bool looks_like_expression(std::string_view t) {
  const std::string s = trim(t);
  if (s.find("${") != std::string::npos) return true;
  // Free text ("X-Y / X-Z projections") must stay text: arithmetic without a reference has to
  // start like a number.
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s.front())) || std::string_view("-+.(").find(s.front()) != std::string_view::npos))
    return false;
  if (s.front() == '(') return true;
  for (const char* op : {" + ", " - ", " * ", " / "})
    if (s.find(op) != std::string::npos) return true;
  return false;
}

std::string sole_reference(std::string_view t) {
  const std::string s = trim(t);
  if (s.size() > 3 && s.rfind("${", 0) == 0 && s.back() == '}' && s.find('}') == s.size() - 1)
    return s.substr(2, s.size() - 3);
  return {};
}

namespace {

// Recursive descent over: expr := term (('+'|'-') term)*, term := unary (('*'|'/') unary)*,
// unary := '-' unary | primary, primary := '(' expr ')' | ${name} | number [unit].
class Parser {
 public:
  Parser(std::string_view s, const std::function<Quantity(const std::string&)>& lookup)
      : s_(s), lookup_(lookup) {}

  Quantity parse() {
    Quantity q = expr();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(s_.substr(pos_)) + "'");
    return q;
  }

 private:
  std::string_view s_;
  const std::function<Quantity(const std::string&)>& lookup_;
  std::size_t pos_ = 0;
  int depth_ = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("in expression '" + std::string(s_) + "': " + what);
  }
  void skip() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  Quantity expr() {
    Quantity a = term();
    while (true) {
      const bool plus = eat('+');
      if (!plus && !eat('-')) return a;
      const Quantity b = term();
      if (!(a.dim == b.dim))
        fail("cannot " + std::string(plus ? "add " : "subtract ") + dim_name(b.dim) + " " +
             (plus ? "to " : "from ") + dim_name(a.dim));
      a.si = plus ? a.si + b.si : a.si - b.si;
    }
  }

  Quantity term() {
    Quantity a = unary();
    while (true) {
      const bool mul = eat('*');
      if (!mul && !eat('/')) return a;
      const Quantity b = unary();
      if (!mul && b.si == 0.0) fail("division by zero");
      a = mul ? Quantity{a.si * b.si, a.dim * b.dim} : Quantity{a.si / b.si, a.dim / b.dim};
      if (!std::isfinite(a.si)) fail("result is not finite");
    }
  }

  Quantity unary() {
    // Count signs in a loop: "- - - ... 1" must not recurse once per sign.
    bool negative = false;
    while (eat('-')) negative = !negative;
    Quantity q = primary();
    if (negative) q.si = -q.si;
    return q;
  }

  Quantity primary() {
    skip();
    if (eat('(')) {
      if (++depth_ > 64) fail("parentheses nested too deeply");
      Quantity q = expr();
      if (!eat(')')) fail("missing ')'");
      --depth_;
      return q;
    }
    if (s_.substr(pos_, 2) == "${") {
      const auto close = s_.find('}', pos_);
      if (close == std::string_view::npos) fail("missing '}' after '${'");
      const std::string name(s_.substr(pos_ + 2, close - pos_ - 2));
      if (name.empty()) fail("empty reference '${}'");
      pos_ = close + 1;
      return lookup_(name);
    }
    // A number, then optionally a unit written without spaces inside it ("lb*in^2").
    const std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.' ||
                                ((s_[pos_] == 'e' || s_[pos_] == 'E') && pos_ > start) ||
                                ((s_[pos_] == '-' || s_[pos_] == '+') && pos_ > start &&
                                 (s_[pos_ - 1] == 'e' || s_[pos_ - 1] == 'E'))))
      ++pos_;
    if (pos_ == start) fail(pos_ < s_.size() ? "expected a number at '" + std::string(s_.substr(pos_)) + "'" : "expected a number at the end");
    std::size_t unit_end = pos_;
    std::size_t p = pos_;
    while (p < s_.size() && s_[p] == ' ') ++p;
    if (p < s_.size() && (std::isalpha(static_cast<unsigned char>(s_[p])) || s_[p] == '%')) {
      unit_end = p;
      while (unit_end < s_.size() && s_[unit_end] != ' ' && s_[unit_end] != ')') ++unit_end;
    }
    const std::string_view text = s_.substr(start, unit_end - start);
    pos_ = unit_end;
    try {
      return parse_quantity(text);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
};

}  // namespace

Quantity evaluate_expression(std::string_view text, const std::function<Quantity(const std::string&)>& lookup) {
  return Parser(text, lookup).parse();
}

}  // namespace blaberus::dsl
