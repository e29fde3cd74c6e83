#pragma once
// Layout and drawing of one page of stacked panels on an initialised PLplot stream.
// Internal to plot/: figure.cpp wraps it with validation and file output.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/figure.h"

class plstream;

namespace blaberus::plot::detail {

struct Page {
  std::string title;                  // over all panels
  std::vector<const Figure*> panels;  // top to bottom; at least one
  bool share_x = false;
  int width_px = 1000, height_px = 750;
  double font_scale = 1.0;
};

// Throws InputError for what would otherwise fail while drawing.
void validate(const Page& page);

// Installs the colour map (slot 0 is the page background); call before plinit.
void set_colours(plstream& pl);

// Draws the page. `page` must have passed validate().
void draw_page(plstream& pl, const Page& page);

// The page's layout as drawn, for checking figures without reading pixels: per panel its
// labels, plot area and legend box (page mm from the bottom left), tick counts; the tick
// label size in points. `page` must have passed validate().
nlohmann::json describe_page(const Page& page);

}  // namespace blaberus::plot::detail
