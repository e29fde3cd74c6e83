#pragma once
// An 8-bit RGBA image, row 0 at the top, and what is done with finished frames: PNG files
// (libpng), text labels (cairo), box-filter downsampling and grids of frames.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace blaberus::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row-major, top row first

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});
  std::uint8_t* at(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4]; }
  const std::uint8_t* at(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4];
  }
  Rgb rgb(int x, int y) const { return {at(x, y)[0], at(x, y)[1], at(x, y)[2]}; }
};

void write_png(const Image& img, const std::filesystem::path& file);  // atomically; RunError on failure
Image read_png(const std::filesystem::path& file);                     // InputError on failure

// Averages each n x n block (supersampling anti-aliasing). width and height must divide by n.
Image downsample(const Image& img, int n);

// The image scaled to fit inside w x h (aspect kept, area-averaged), centred on white.
Image fit_into(const Image& img, int w, int h);

// Text in the image's top-left corner (or at x, y: the baseline's left end), DejaVu Sans.
void draw_text(Image& img, const std::string& text, double x, double y, double size_px, Rgb colour = {20, 20, 20});

// Frames in a grid of `columns`, each with its caption under it, on a white page.
Image contact_sheet(const std::vector<Image>& frames, const std::vector<std::string>& captions, int columns, int gap = 8);

// Images next to each other, tops aligned.
Image side_by_side(const std::vector<Image>& images, int gap = 8);

// Largest per-channel difference and the fraction of pixels differing by more than `tol`
// (images of different sizes: max = 255, fraction = 1).
struct ImageDiff {
  int max_channel = 0;
  double mean_abs = 0.0;
  double fraction_over = 0.0;
};
ImageDiff compare(const Image& a, const Image& b, int tol);

}  // namespace blaberus::render
