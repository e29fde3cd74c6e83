#pragma once
// Typed errors of the engine. Library code throws these; the CLI maps them to exit codes:
// InputError -> 2 (a user's file or argument is wrong), RunError -> 1 (the run itself failed).
#include <stdexcept>
#include <string>
#include <vector>

namespace blaberus {

// Where a value came from: a file, line and column (1-based). line == 0 means "no line"
// (a command-line override, a built-in default, or a file without lines such as binary input).
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:col", "file" or "<command line>"
};

// One problem found in user input.
struct Diagnostic {
  SourceLoc loc;
  std::string key_path;  // "robot.legs.front.l1", empty where none applies
  std::string message;   // what is wrong and what was expected
  std::string hint;      // "did you mean ...", or how to fix it; may be empty
  std::string str() const;
};

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diags);
  // One located problem: the common case.
  InputError(SourceLoc loc, std::string key_path, std::string message, std::string hint = {});
  explicit InputError(const std::string& message);
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }

 private:
  InputError(std::vector<Diagnostic> distinct_diags, int);  // already without repeats
  std::vector<Diagnostic> diags_;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace blaberus
