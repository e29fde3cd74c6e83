#include "plot/figure.h"

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "common/xml_escape.h"
#include "plot/geometry.h"
#include "plot/plplot_stream.h"
#include "plot/render.h"

namespace blaberus::plot {
namespace {

// SVG text: the figure's words as valid UTF-8, escaped.
std::string svg_text(std::string_view text) { return xml_escape(detail::valid_utf8(text)); }

// cairo writes SVG text as glyph outlines. <title> and <desc> keep the words searchable and
// give screen readers a name for the figure.
void add_svg_metadata(const std::filesystem::path& file, const detail::Page& page) {
  std::string title = page.title, desc;
  const bool many = page.panels.size() > 1;
  for (std::size_t i = 0; i < page.panels.size(); ++i) {
    const Figure& f = *page.panels[i];
    if (title.empty()) title = f.title;
    std::string labels;
    for (const auto& s : f.series)
      if (!s.label.empty()) labels += (labels.empty() ? "" : ", ") + s.label;
    std::string line =
        many ? fmt::format("Panel {}: {}", i + 1, f.title.empty() ? "" : f.title + "; ") : "";
    line += fmt::format("x: {}; y: {}", f.xlabel, f.ylabel);
    if (!labels.empty()) line += "; series: " + labels;
    if (i > 0) desc += '\n';  // one line per panel
    desc += svg_text(line);
  }
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string svg = ss.str();
  const auto open = svg.find("<svg");
  const auto end = open == std::string::npos ? open : svg.find('>', open);
  if (end == std::string::npos) throw RunError("no <svg> element in " + file.string());
  svg.insert(end + 1, "\n<title>" + svg_text(title) + "</title>\n<desc>" + desc + "</desc>");
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << svg;
  out.close();
  if (!out) throw RunError("cannot write " + file.string());
}

void save_page(const detail::Page& page, const std::filesystem::path& stem, Formats formats) {
  if (stem.empty() || !stem.has_filename())
    throw InputError("figure path '" + stem.string() + "' has no file name");
  if (page.width_px < 50 || page.width_px > 10000 || page.height_px < 50 || page.height_px > 10000)
    throw InputError(
        fmt::format("figure size {} x {} px is outside 50..10000", page.width_px, page.height_px));
  if (!(page.font_scale >= 0.1 && page.font_scale <= 10.0))
    throw InputError(fmt::format("figure font scale {} is outside 0.1..10", page.font_scale));
  detail::validate(page);  // every input error before any output
  // BLABERUS_FIGURE_AUDIT=FILE: one JSON line per figure with its layout (tests/cli/figure_audit.sh).
  if (const char* audit = std::getenv("BLABERUS_FIGURE_AUDIT"); audit && *audit) {
    nlohmann::json line = detail::describe_page(page);
    line["stem"] = stem.string();
    std::ofstream(audit, std::ios::app) << line.dump() << "\n";
  }

  using detail::FileKind;
  for (FileKind kind : {FileKind::png, FileKind::svg, FileKind::pdf}) {
    const bool wanted = kind == FileKind::png   ? formats.png
                        : kind == FileKind::svg ? formats.svg
                                                : formats.pdf;
    if (!wanted) continue;
    const std::filesystem::path path = stem.string() + "." + detail::extension(kind);
    std::function<void(const std::filesystem::path&)> finish;
    if (kind == FileKind::svg)
      finish = [&](const std::filesystem::path& partial) { add_svg_metadata(partial, page); };
    detail::render_to_file(
        kind, path, page.width_px, page.height_px, [](plstream& pl) { detail::set_colours(pl); },
        [&](plstream& pl) { detail::draw_page(pl, page); }, finish);
  }
}

}  // namespace

void save_figure(const Figure& figure, const std::filesystem::path& stem, Formats formats) {
  detail::Page page;
  page.panels = {&figure};
  page.width_px = figure.width_px;
  page.height_px = figure.height_px;
  page.font_scale = figure.font_scale;
  save_page(page, stem, formats);
}

void save_figure(const MultiFigure& figure, const std::filesystem::path& stem, Formats formats) {
  static const Figure empty;  // no panels: still a page with axes, not an error
  detail::Page page;
  page.title = figure.title;
  for (const auto& f : figure.panels) page.panels.push_back(&f);
  if (page.panels.empty()) page.panels.push_back(&empty);
  page.share_x = figure.share_x;
  const int n = static_cast<int>(page.panels.size());
  page.width_px = figure.width_px;
  page.height_px =
      figure.height_px > 0 ? figure.height_px : 300 * n + (figure.title.empty() ? 0 : 60);
  page.font_scale = figure.font_scale;
  save_page(page, stem, formats);
}

}  // namespace blaberus::plot
