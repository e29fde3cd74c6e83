#include "render/image.h"

#include <cairo.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/atomic_file.h"
#include "common/errors.h"

namespace blaberus::render {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4) {
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill[0];
    rgba[i + 1] = fill[1];
    rgba[i + 2] = fill[2];
    rgba[i + 3] = 255;
  }
}

void write_png(const Image& img, const std::filesystem::path& file) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  p.width = static_cast<png_uint_32>(img.width);
  p.height = static_cast<png_uint_32>(img.height);
  p.format = PNG_FORMAT_RGB;
  // Opaque frames: drop alpha so viewers and video encoders see plain RGB.
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3);
  for (std::size_t i = 0, j = 0; i < img.rgba.size(); i += 4, j += 3) std::copy_n(&img.rgba[i], 3, &rgb[j]);
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&p, nullptr, &size, 0, rgb.data(), 0, nullptr))
    throw RunError("cannot encode PNG " + file.string() + ": " + p.message);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&p, bytes.data(), &size, 0, rgb.data(), 0, nullptr))
    throw RunError("cannot encode PNG " + file.string() + ": " + p.message);
  bytes.resize(size);
  write_file_atomic(file, bytes);
}

Image read_png(const std::filesystem::path& file) {
  png_image p{};
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&p, file.string().c_str()))
    throw InputError(SourceLoc{file.string(), 0, 0}, "", std::string("cannot read PNG: ") + p.message);
  p.format = PNG_FORMAT_RGBA;
  Image img(static_cast<int>(p.width), static_cast<int>(p.height));
  if (!png_image_finish_read(&p, nullptr, img.rgba.data(), 0, nullptr)) {
    png_image_free(&p);
    throw InputError(SourceLoc{file.string(), 0, 0}, "", std::string("cannot decode PNG: ") + p.message);
  }
  return img;
}

Image downsample(const Image& img, int n) {
  if (n <= 1) return img;
  Image out(img.width / n, img.height / n);
  const int nn = n * n;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < n; ++dy) {
        const std::uint8_t* row = img.at(x * n, y * n + dy);
        for (int dx = 0; dx < n; ++dx)
          for (int c = 0; c < 4; ++c) sum[c] += row[dx * 4 + c];
      }
      std::uint8_t* o = out.at(x, y);
      for (int c = 0; c < 4; ++c) o[c] = static_cast<std::uint8_t>((sum[c] + nn / 2) / nn);
    }
  return out;
}

Image fit_into(const Image& img, int w, int h) {
  Image out(w, h);
  if (img.width <= 0 || img.height <= 0) return out;
  const double k = std::min(static_cast<double>(w) / img.width, static_cast<double>(h) / img.height);
  const int sw = std::max(1, static_cast<int>(img.width * k)), sh = std::max(1, static_cast<int>(img.height * k));
  const int ox = (w - sw) / 2, oy = (h - sh) / 2;
  for (int y = 0; y < sh; ++y)
    for (int x = 0; x < sw; ++x) {
      // The source pixels this one covers: their mean (a box filter, so thin lines stay visible).
      const int x0 = static_cast<int>(x / k), x1 = std::max(x0 + 1, std::min(img.width, static_cast<int>((x + 1) / k)));
      const int y0 = static_cast<int>(y / k), y1 = std::max(y0 + 1, std::min(img.height, static_cast<int>((y + 1) / k)));
      long sum[4] = {0, 0, 0, 0};
      for (int yy = y0; yy < y1 && yy < img.height; ++yy)
        for (int xx = x0; xx < x1 && xx < img.width; ++xx)
          for (int c = 0; c < 4; ++c) sum[c] += img.at(xx, yy)[c];
      const long n = std::max(1L, static_cast<long>(std::min(y1, img.height) - y0) * (std::min(x1, img.width) - x0));
      std::uint8_t* o = out.at(ox + x, oy + y);
      for (int c = 0; c < 4; ++c) o[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  return out;
}

void draw_text(Image& img, const std::string& text, double x, double y, double size_px, Rgb colour) {
  // cairo draws on premultiplied ARGB32 (BGRA bytes on little-endian); the frames are opaque.
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, img.width);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(stride) * static_cast<std::size_t>(img.height));
  for (int yy = 0; yy < img.height; ++yy)
    for (int xx = 0; xx < img.width; ++xx) {
      const std::uint8_t* s = img.at(xx, yy);
      auto* d = reinterpret_cast<std::uint32_t*>(&buf[static_cast<std::size_t>(yy) * static_cast<std::size_t>(stride)]) + xx;
      *d = 0xff000000u | (std::uint32_t{s[0]} << 16) | (std::uint32_t{s[1]} << 8) | s[2];
    }
  cairo_surface_t* surf = cairo_image_surface_create_for_data(buf.data(), CAIRO_FORMAT_ARGB32, img.width, img.height, stride);
  cairo_t* cr = cairo_create(surf);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  cairo_set_source_rgb(cr, colour[0] / 255.0, colour[1] / 255.0, colour[2] / 255.0);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
  cairo_destroy(cr);
  cairo_surface_flush(surf);
  cairo_surface_destroy(surf);
  for (int yy = 0; yy < img.height; ++yy)
    for (int xx = 0; xx < img.width; ++xx) {
      const std::uint32_t v = *(reinterpret_cast<const std::uint32_t*>(&buf[static_cast<std::size_t>(yy) * static_cast<std::size_t>(stride)]) + xx);
      std::uint8_t* d = img.at(xx, yy);
      d[0] = static_cast<std::uint8_t>(v >> 16);
      d[1] = static_cast<std::uint8_t>(v >> 8);
      d[2] = static_cast<std::uint8_t>(v);
      d[3] = 255;
    }
}

namespace {
void blit(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height && y0 + y < dst.height; ++y)
    std::copy_n(src.at(0, y), static_cast<std::size_t>(std::min(src.width, dst.width - x0)) * 4, dst.at(x0, y0 + y));
}
}  // namespace

Image contact_sheet(const std::vector<Image>& frames, const std::vector<std::string>& captions, int columns, int gap) {
  if (frames.empty()) return Image(1, 1);
  columns = std::max(1, std::min(columns, static_cast<int>(frames.size())));
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  const int fw = frames.front().width, fh = frames.front().height;
  const int caption_h = std::max(14, fh / 12);
  Image sheet(gap + columns * (fw + gap), gap + rows * (fh + caption_h + gap));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
    const int x = gap + c * (fw + gap), y = gap + r * (fh + caption_h + gap);
    blit(sheet, frames[i], x, y);
    if (i < captions.size()) draw_text(sheet, captions[i], x + 2, y + fh + 0.8 * caption_h, 0.7 * caption_h);
  }
  return sheet;
}

Image side_by_side(const std::vector<Image>& images, int gap) {
  int w = 0, h = 0;
  for (const auto& i : images) {
    w += i.width + (w ? gap : 0);
    h = std::max(h, i.height);
  }
  Image out(std::max(w, 1), std::max(h, 1));
  int x = 0;
  for (const auto& i : images) {
    blit(out, i, x, 0);
    x += i.width + gap;
  }
  return out;
}

ImageDiff compare(const Image& a, const Image& b, int tol) {
  ImageDiff d;
  if (a.width != b.width || a.height != b.height) return {255, 255.0, 1.0};
  std::size_t over = 0;
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) {
      const int v = std::abs(int{a.rgba[i + static_cast<std::size_t>(c)]} - int{b.rgba[i + static_cast<std::size_t>(c)]});
      m = std::max(m, v);
      sum += v;
    }
    d.max_channel = std::max(d.max_channel, m);
    over += m > tol ? 1 : 0;
  }
  const double n = static_cast<double>(a.rgba.size() / 4);
  d.mean_abs = n > 0 ? sum / (3 * n) : 0;
  d.fraction_over = n > 0 ? static_cast<double>(over) / n : 0;
  return d;
}

}  // namespace blaberus::render
