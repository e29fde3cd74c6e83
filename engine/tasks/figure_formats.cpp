#include "tasks/figure_formats.h"

namespace blaberus::tasks {

plot::Formats figure_formats(const dsl::OutputConfig& out) {
  plot::Formats f{false, false, false};
  for (auto x : out.figure_formats) {
    if (x == dsl::FigureFormat::Png) f.png = true;
    if (x == dsl::FigureFormat::Svg) f.svg = true;
    if (x == dsl::FigureFormat::Pdf) f.pdf = true;
  }
  return f;
}

}  // namespace blaberus::tasks
