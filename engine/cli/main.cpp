// The `blaberus` command. Each subcommand lives in its own file; this one wires them up and
// maps errors to exit codes: 2 for bad input (a scenario, robot file or argument), 1 for a
// failed run.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <iostream>

#include "cli/commands.h"
#include "common/errors.h"
#include "common/version.h"

int main(int argc, char** argv) {
  using namespace blaberus;
  CLI::App app{"blaberus: scenario engine for pneumatic, cockroach-inspired hexapod robots.\n"
               "Example: blaberus run scenarios/workspace_front.yaml"};
  app.set_version_flag("--version", std::string(kEngineVersion) + " (" + kGitHash + ")");
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 run failed, 2 bad input (scenario, robot file or arguments).\n"
             "Run 'blaberus COMMAND --help' for a command's options and an example.");
  cli::register_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const RunError& e) {
    std::cerr << "run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
  return cli::exit_code();
}
