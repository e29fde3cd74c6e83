// blaberus hw: tools for the real robot's link. `hw keygen FILE` writes the shared key the udp
// and serial transports authenticate every frame with (hardware/PROTOCOL.md), readable only by
// its owner; the same file goes to the board (blaberus-board reads the scenario's key_file).
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.h"
#include "common/errors.h"
#include "link/link_key.h"

namespace blaberus::cli {

void add_hw_command(CLI::App& app) {
  auto* hw = app.add_subcommand("hw", "Tools for the real robot's I/O board link");
  hw->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  auto* keygen = hw->add_subcommand("keygen", "Write a new random link key (64 hex characters, mode 0600).\nExample: blaberus hw keygen output/board.key");
  keygen->add_option("file", *file, "where to write the key")->required();
  keygen->add_flag("--force", *force, "replace an existing key file");
  keygen->callback([file, force] {
    const std::filesystem::path p(*file);
    if (std::filesystem::exists(p) && !*force)
      throw InputError(SourceLoc{p.string()}, "", "the key file exists; a new key would lock out every board that has the old one", "--force to replace it");
    if (!p.parent_path().empty()) std::filesystem::create_directories(p.parent_path());
    if (*force) std::filesystem::remove(p);
    hardware::write_key_file(p.string(), hardware::LinkKey::generate());
    fmt::print("wrote a new link key to {} (mode 0600); give the board the same file\n", p.string());
  });
}

}  // namespace blaberus::cli
