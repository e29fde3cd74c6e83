#include "plant/calibration_fit.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/csv_cells.h"
#include "common/errors.h"
#include "dsl/archive.h"

namespace blaberus::hardware {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2 || y.size() != n) throw RunError(fmt::format("a line needs two points or more, not {}", n));
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= static_cast<double>(n), my /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  if (!(sxx > 1e-12)) throw RunError("the readings do not differ: no line through them (did the joint or the line move between the points?)");
  LineFit f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.points = static_cast<int>(n);
  for (std::size_t i = 0; i < n; ++i) f.max_residual = std::max(f.max_residual, std::abs(y[i] - (f.slope * x[i] + f.intercept)));
  return f;
}

std::vector<CalibrationPair> load_calibration_pairs(const std::filesystem::path& file, const std::vector<std::string>& known) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{file.string()}, "", "cannot read the calibration pairs file", "check the path and its permissions");
  std::vector<CalibrationPair> out;
  std::vector<Diagnostic> diags;
  bool header = false;
  for_each_csv_line(in, [&](int line, const std::vector<CsvCell>& cells) {
    const auto at = [&](int col) { return SourceLoc{file.string(), line, col}; };
    if (!header) {
      header = true;
      if (cells.size() != 3 || cells[0].text != "channel" || cells[1].text != "reading" || cells[2].text != "value")
        diags.push_back({at(1), "", "the first row must be the header channel,reading,value", ""});
      return;
    }
    if (cells.size() != 3) {
      diags.push_back({at(1), "", fmt::format("{} cells; a row is channel,reading,value", cells.size()), ""});
      return;
    }
    CalibrationPair p;
    p.channel = cells[0].text;
    p.line = line;
    if (std::find(known.begin(), known.end(), p.channel) == known.end()) {
      diags.push_back({at(cells[0].column), "", fmt::format("no channel called '{}' here", p.channel),
                       known.empty() ? "" : fmt::format("channels are named like {}", known.front())});
      return;
    }
    for (int k = 1; k <= 2; ++k) {
      const auto& t = cells[static_cast<std::size_t>(k)].text;
      double v = 0;
      std::size_t used = 0;
      try {
        v = std::stod(t, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != t.size() || t.empty() || !std::isfinite(v)) {
        diags.push_back({at(cells[static_cast<std::size_t>(k)].column), "", fmt::format("'{}' is not a number", t), ""});
        return;
      }
      (k == 1 ? p.reading : p.value) = v;
    }
    if (p.reading < 0 || p.reading > 255) {
      diags.push_back({at(cells[1].column), "", fmt::format("reading {} is outside the A/D's 8-bit counts 0..255", p.reading), ""});
      return;
    }
    out.push_back(p);
  });
  if (!header) diags.push_back({SourceLoc{file.string()}, "", "no header row channel,reading,value", ""});
  else if (out.empty() && diags.empty()) diags.push_back({SourceLoc{file.string()}, "", "no pairs", "one row per reading: channel,reading,value"});
  if (!diags.empty()) throw InputError(std::move(diags));
  return out;
}

std::string calibration_pairs_csv(const std::vector<CalibrationPair>& pairs, const std::string& what) {
  std::string s = fmt::format("# {}: reading in 8-bit A/D counts; blaberus hw calibrate ... --from this file fits them again\nchannel,reading,value\n", what);
  for (const auto& p : pairs) s += fmt::format("{},{:.4f},{:.4f}\n", p.channel, p.reading, p.value);
  return s;
}

std::vector<ChannelFit> fit_channels(const std::vector<CalibrationPair>& pairs, double bound) {
  std::vector<std::string> order;
  for (const auto& p : pairs)
    if (std::find(order.begin(), order.end(), p.channel) == order.end()) order.push_back(p.channel);
  std::vector<ChannelFit> out;
  for (const auto& name : order) {
    std::vector<double> x, y;
    for (const auto& p : pairs)
      if (p.channel == name) x.push_back(p.reading), y.push_back(p.value);
    ChannelFit f;
    f.channel = name;
    try {
      f.fit = fit_line(x, y);
      if (f.fit.max_residual > bound) {
        f.poor = true;
        f.problem = fmt::format("a pair lies {:.2f} from the line, beyond the bound {:.2f}", f.fit.max_residual, bound);
      } else if (f.fit.points < 3) {
        f.problem = "two points: the fit cannot show a residual";
      }
    } catch (const RunError& e) {
      f.poor = true;
      f.problem = e.what();
    }
    out.push_back(f);
  }
  return out;
}

namespace {

const ChannelFit* fit_for(const std::vector<ChannelFit>& fits, const std::string& name) {
  for (const auto& f : fits)
    if (f.channel == name && !f.poor) return &f;
  return nullptr;
}

std::string quoted(const std::string& s) { return s.find(',') == std::string::npos ? s : "\"" + s + "\""; }

}  // namespace

std::string joint_calibration_csv(const std::vector<ChannelFit>& fits, const model::JointCalibrationTable* previous, const seam::PlantLayout& layout,
                                  const std::string& provenance) {
  std::string s = fmt::format(
      "# Joint angle sensor calibration, table 11's form (reading = b + m * angle in degrees, 8-bit counts).\n"
      "# {}\n"
      "# Rows marked 'hw calibrate' were fitted from readings at measured angles (engine convention);\n"
      "# the others are as they were.\n"
      "index,label,joint,b,m,convention,note\n",
      provenance);
  for (int j = 0; j < layout.joint_count(); ++j) {
    const std::string& name = layout.joint_name(j);
    const model::CalibrationRow* row = nullptr;
    if (previous)
      for (const auto& r : previous->rows)
        if (r.joint == name) row = &r;
    const int index = row ? row->index : j;
    const std::string label = row ? row->label : name;
    if (const auto* f = fit_for(fits, name)) {
      s += fmt::format("{},{},{},{:.4f},{:.5f},engine,{}\n", index, quoted(label), name, angle_b(f->fit), angle_m(f->fit),
                       quoted(fmt::format("hw calibrate: {} points, largest residual {:.2f} deg", f->fit.points, f->fit.max_residual)));
    } else if (row) {
      s += fmt::format("{},{},{},{},{},{},{}\n", index, quoted(label), name, row->b, row->m, dsl::enum_name(row->convention), quoted(row->note));
    } else {
      throw RunError(fmt::format("{} has no fit and no previous calibration row", name));
    }
  }
  return s;
}

std::string pressure_calibration_csv(const std::vector<ChannelFit>& fits, const PressureCalibration& previous, const seam::PlantLayout& layout,
                                     const std::string& provenance) {
  std::string s = fmt::format(
      "# Pressure line calibration: p [psi gauge] = m * reading + b, reading in 8-bit A/D counts.\n"
      "# {}\n"
      "line,m,b\n",
      provenance);
  for (int l = 0; l < 2 * layout.joint_count(); ++l) {
    const std::string name = layout.joint_name(l / 2) + (l % 2 ? ".extensor" : ".flexor");
    if (const auto* f = fit_for(fits, name)) s += fmt::format("{},{:.5f},{:.4f}\n", name, f->fit.slope, f->fit.intercept);
    else {
      const auto& p = previous.lines.at(static_cast<std::size_t>(l));
      s += fmt::format("{},{},{}\n", name, p.m, p.b);
    }
  }
  return s;
}

}  // namespace blaberus::hardware
