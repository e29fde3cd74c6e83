// libFuzzer target: bytes -> dsl::parse_yaml -> dsl::evaluate_params -> typed read of a
// dsl::Scenario (and, when that types, the resolved dump and the model compile). Bad input may
// only ever be an InputError; any other exception, a crash, a sanitizer report, a hang (-timeout)
// or unbounded memory (-rss_limit_mb) is a bug.
//
// Each input is tried twice: as a whole document, and as an overlay deep-merged onto the shipped
// default scenario (what `extends:` does), so that small inputs reach the robot and workspace
// code with everything else valid.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "common/errors.h"
#include "dsl/resolve.h"
#include "dsl/scenario.h"
#include "dsl/tree.h"
#include "model/model.h"

namespace {

using namespace blaberus;

const dsl::Node* g_base = nullptr;  // workspace_right_legs.yaml merged with its robot file, params not evaluated

[[noreturn]] void bad_exception(const char* what, const char* type) {
  std::fprintf(stderr, "\n*** scenario_parser_fuzz: an exception other than InputError escaped: %s: %s\n", type, what);
  std::abort();
}

template <class F>
void only_input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    // Every diagnostic must render (file:line:col: error: ...).
    for (const auto& d : e.diagnostics()) (void)d.str();
  } catch (const std::exception& e) {
    bad_exception(e.what(), typeid(e).name());
  } catch (...) {
    bad_exception("(not a std::exception)", "?");
  }
}

void type_and_compile(dsl::Node tree) {
  dsl::evaluate_params(tree);
  (void)dsl::to_json(tree);
  dsl::ParseContext ctx;
  dsl::Scenario s;
  dsl::read_value(tree, s, "", ctx, {});
  if (!ctx.diags.empty()) throw InputError(std::move(ctx.diags));
  (void)dsl::resolved_json(s).dump();
  (void)model::compile_model(s.robot, s.workspace.rom, &ctx.sources);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  try {
    static const dsl::Node base = dsl::load_merged(BLABERUS_SOURCE_DIR "/scenarios/workspace_right_legs.yaml");
    g_base = &base;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scenario_parser_fuzz: cannot load the base scenario (%s); fuzzing documents alone\n", e.what());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dsl::Node doc;
  bool parsed = false;
  only_input_error([&] {
    doc = dsl::parse_yaml(text, "fuzz.yaml");
    parsed = true;
  });
  if (!parsed) return 0;
  only_input_error([&] { type_and_compile(doc); });
  if (g_base && doc.is_map()) {
    only_input_error([&] {
      dsl::Node merged = *g_base;
      dsl::merge_into(merged, doc);
      type_and_compile(std::move(merged));
    });
  }
  return 0;
}
