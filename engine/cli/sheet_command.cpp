// blaberus sheet PNG... -o FILE: a contact sheet of figures or snapshots, each scaled into one
// cell with its file name under it (the README's sheet of every shipped figure is made so).
#include <fmt/format.h>

#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "common/errors.h"
#include "render/image.h"

namespace blaberus::cli {
namespace {

struct SheetArgs {
  std::vector<std::string> images;
  std::string out;
  int columns = 4;
  int cell_width = 320, cell_height = 240;
  std::string relative_to;
};

void run_sheet(const SheetArgs& a) {
  if (a.columns < 1 || a.columns > 32) throw InputError(SourceLoc{"--columns", 0, 0}, "", "columns must be 1 to 32", "");
  if (a.cell_width < 32 || a.cell_width > 4096 || a.cell_height < 32 || a.cell_height > 4096)
    throw InputError(SourceLoc{"--cell-width/--cell-height", 0, 0}, "", "cells must be 32 to 4096 pixels a side", "");
  std::vector<render::Image> cells;
  std::vector<std::string> captions;
  for (const auto& file : a.images) {
    cells.push_back(render::fit_into(render::read_png(file), a.cell_width, a.cell_height));
    const std::filesystem::path p(file);
    std::string caption = a.relative_to.empty() ? p.filename().string() : std::filesystem::relative(p, a.relative_to).string();
    // "<run>/figures/<name>.png" says "<run>/<name>" in less room.
    if (const auto f = caption.find("/figures/"); f != std::string::npos) caption.replace(f, 9, "/");
    if (caption.size() > 4 && caption.ends_with(".png")) caption.resize(caption.size() - 4);
    captions.push_back(caption);
  }
  render::write_png(render::contact_sheet(cells, captions, a.columns), a.out);
  fmt::print("{} image(s) on {}\n", cells.size(), a.out);
}

}  // namespace

void add_sheet_command(CLI::App& app) {
  auto args = std::make_shared<SheetArgs>();
  auto* c = app.add_subcommand("sheet", "A contact sheet of PNG figures or snapshots, each scaled into one cell and captioned.\n"
                                        "Example: blaberus sheet output/RUN/figures/*.png -o sheet.png --columns 3");
  c->add_option("images", args->images, "PNG files")->required()->check(CLI::ExistingFile);
  c->add_option("-o,--out", args->out, "PNG file to write")->required();
  c->add_option("--columns", args->columns, "cells per row")->capture_default_str();
  c->add_option("--cell-width", args->cell_width, "cell width in pixels")->capture_default_str();
  c->add_option("--cell-height", args->cell_height, "cell height in pixels")->capture_default_str();
  c->add_option("--relative-to", args->relative_to, "captions are paths relative to this folder (default: file names)");
  c->callback([args] { run_sheet(*args); });
}

}  // namespace blaberus::cli
