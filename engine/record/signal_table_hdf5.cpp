// SignalTable::read_hdf5: signals.h5 (layout in hdf5_util.h) into the same table the CSV reader
// gives. Rows are the union of all decimation groups' sample times; a tick's time is the same
// double in every group, so merging by exact equality lines rows up as in the CSV.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>

#include "common/errors.h"
#include "record/hdf5_util.h"
#include "common/errors.h"
#include "record/signal_name.h"
#include "record/signal_table.h"

namespace blaberus::record {
namespace {

struct H5Source {
  std::string file;
  [[noreturn]] void fail(const std::string& message, const std::string& key = {}) const {
    throw InputError(SourceLoc{file, 0, 0}, key, message);
  }
};

// Opens a 1-D dataset and returns it with its length; fails with a message naming `path`.
std::pair<h5::Handle, hsize_t> open_vector(const H5Source& src, hid_t file, const std::string& path) {
  h5::Handle ds(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds) src.fail(fmt::format("dataset '{}' is missing", path));
  const h5::Handle space(H5Dget_space(ds.get()), H5Sclose);
  if (!space || H5Sget_simple_extent_ndims(space.get()) != 1) src.fail(fmt::format("'{}' is not 1-D", path));
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.get(), &n, nullptr);
  return {std::move(ds), n};
}

std::vector<double> read_doubles(const H5Source& src, hid_t file, const std::string& path) {
  auto [ds, n] = open_vector(src, file, path);
  const h5::Handle type(H5Dget_type(ds.get()), H5Tclose);
  if (!type || H5Tget_class(type.get()) != H5T_FLOAT) src.fail(fmt::format("'{}' is not floating point", path));
  std::vector<double> v(n);
  if (n > 0 && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    src.fail(fmt::format("cannot read '{}'", path));
  return v;
}

std::vector<std::string> read_names(const H5Source& src, hid_t file) {
  auto [ds, n] = open_vector(src, file, h5::kNamesDataset);
  const h5::Handle file_type(H5Dget_type(ds.get()), H5Tclose);
  if (!file_type || H5Tis_variable_str(file_type.get()) <= 0)
    src.fail("'/signal_names' is not a list of variable-length strings");
  const h5::Handle type = h5::string_type();
  std::vector<char*> ptrs(n, nullptr);
  if (n > 0 && H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    src.fail("cannot read '/signal_names'");
  std::vector<std::string> names;
  for (char* p : ptrs) {
    names.emplace_back(p ? p : "");
    if (p) H5free_memory(p);
  }
  return names;
}

// Sample times must increase strictly, or rows cannot be lined up.
void check_increasing(const H5Source& src, const std::vector<double>& t, const std::string& path) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1])) src.fail(fmt::format("times in '{}' do not increase at sample {}", path, i));
}

}  // namespace

SignalTable SignalTable::read_hdf5(const std::filesystem::path& path) {
  const H5Source src{path.string()};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("cannot open signal file '{}'", path.string()));
  const h5::QuietErrors quiet;
  const h5::Handle file(H5Fopen(path.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file) src.fail("not a readable HDF5 file (a .partial left by a crashed run may be unreadable)");
  const auto format = h5::read_string_attribute(file.get(), "format");
  if (format != std::string(h5::kFormat))
    src.fail(fmt::format("not a blaberus signal file (no format attribute '{}')", h5::kFormat));
  const auto version = h5::read_int_attribute(file.get(), "version");
  if (version != h5::kFormatVersion)
    src.fail(fmt::format("signal file format version {} is not supported (this engine reads version {})",
                         version ? std::to_string(*version) : "?", h5::kFormatVersion));

  const std::vector<std::string> names = read_names(src, file.get());
  struct Raw {
    std::string unit;
    int decimation;
    std::vector<double> values;
    std::string description;
  };
  std::vector<Raw> raw;
  std::map<int, std::vector<double>> times;  // decimation -> sample times
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (auto p = signal_name_problem(name); !p.empty()) src.fail(fmt::format("signal name '{}' {}", name, p));
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), name) != names.begin() + static_cast<std::ptrdiff_t>(i))
      src.fail("signal appears twice in '/signal_names'", name);
    const std::string ds_path = h5::signal_path(name);
    const h5::Handle ds(H5Dopen2(file.get(), ds_path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds) src.fail(fmt::format("dataset '{}' is missing", ds_path), name);
    const auto unit = h5::read_string_attribute(ds.get(), "unit");
    const auto decimation = h5::read_int_attribute(ds.get(), "decimation");
    if (!unit || !unit_problem(*unit).empty()) src.fail("missing or malformed 'unit' attribute", name);
    if (!decimation || *decimation < 1) src.fail("missing or malformed 'decimation' attribute", name);
    raw.push_back({*unit, *decimation, read_doubles(src, file.get(), ds_path),
                   h5::read_string_attribute(ds.get(), "description").value_or("")});
    if (!times.contains(*decimation)) {
      const std::string tp = h5::time_path(*decimation);
      times[*decimation] = read_doubles(src, file.get(), tp);
      check_increasing(src, times[*decimation], tp);
    }
    if (raw.back().values.size() != times[*decimation].size())
      src.fail(fmt::format("{} samples but {} times in '{}'", raw.back().values.size(),
                           times[*decimation].size(), h5::time_path(*decimation)),
               name);
  }

  std::vector<double> all;
  for (const auto& [d, t] : times) all.insert(all.end(), t.begin(), t.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());

  // Row index of each sample time, per decimation group.
  std::map<int, std::vector<std::size_t>> rows_of;
  for (const auto& [d, t] : times) {
    auto& rows = rows_of[d];
    for (double x : t) rows.push_back(static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), x) - all.begin()));
  }

  std::vector<SignalColumn> columns;
  for (std::size_t i = 0; i < names.size(); ++i) {
    SignalColumn col{names[i], raw[i].unit, std::vector<double>(all.size(), std::numeric_limits<double>::quiet_NaN()),
                     std::vector<bool>(all.size(), false), raw[i].description};
    const auto& rows = rows_of[raw[i].decimation];
    for (std::size_t j = 0; j < rows.size(); ++j) {
      col.values[rows[j]] = raw[i].values[j];
      col.present[rows[j]] = true;
    }
    columns.push_back(std::move(col));
  }
  return SignalTable(path, std::move(all), std::move(columns));
}

}  // namespace blaberus::record
