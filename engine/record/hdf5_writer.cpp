#include "record/hdf5_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "common/errors.h"
#include "record/hdf5_util.h"

namespace blaberus::record {
namespace {

// One appendable dataset and the values waiting to be appended to it.
struct Series {
  h5::Handle dataset;
  std::vector<double> pending;
  hsize_t written = 0;
  std::string name;  // for error messages
};

void flush(Series& s) {
  if (s.pending.empty()) return;
  const h5::QuietErrors quiet;
  const hsize_t n = s.pending.size();
  const hsize_t size = s.written + n;
  h5::checked(H5Dset_extent(s.dataset.get(), &size), "extending " + s.name);
  const h5::Handle file_space = h5::checked(H5Dget_space(s.dataset.get()), H5Sclose, "dataspace of " + s.name);
  h5::checked(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &s.written, nullptr, &n, nullptr),
              "selecting in " + s.name);
  const h5::Handle mem_space = h5::checked(H5Screate_simple(1, &n, nullptr), H5Sclose, "memory space");
  h5::checked(H5Dwrite(s.dataset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT,
                       s.pending.data()),
              "writing " + s.name);
  s.written = size;
  s.pending.clear();
}

Series create_series(hid_t file, const std::string& path, hsize_t chunk) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  const h5::Handle space = h5::checked(H5Screate_simple(1, &zero, &unlimited), H5Sclose, "dataspace");
  const h5::Handle dcpl = h5::checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset properties");
  h5::checked(H5Pset_chunk(dcpl.get(), 1, &chunk), "chunking");
  const h5::Handle lcpl = h5::checked(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link properties");
  h5::checked(H5Pset_create_intermediate_group(lcpl.get(), 1), "intermediate groups");
  Series s;
  s.name = path;
  s.dataset = h5::checked(
      H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
      H5Dclose, "creating " + path);
  s.pending.reserve(chunk);
  return s;
}

}  // namespace

struct Hdf5Writer::Impl {
  h5::Handle file;
  std::vector<Series> signals;
  std::vector<int> decimation;       // per signal
  std::vector<Series> times;         // per distinct decimation
  std::vector<int> time_decimation;  // the decimation of each entry of `times`
  std::size_t chunk = 0;

  void push(Series& s, double v) {
    s.pending.push_back(v);
    if (s.pending.size() >= chunk) flush(s);
  }
};

Hdf5Writer::Hdf5Writer(std::filesystem::path path, std::size_t chunk_rows)
    : path_(std::move(path)), chunk_rows_(chunk_rows) {
  if (chunk_rows_ == 0) throw std::invalid_argument("Hdf5Writer: chunk must be at least 1 row");
}

Hdf5Writer::~Hdf5Writer() {
  if (!impl_) return;
  const h5::QuietErrors quiet;
  impl_.reset();  // closes datasets, then the file; pending values are dropped with the run
}

void Hdf5Writer::open(const std::vector<SignalInfo>& signals) {
  if (impl_) throw std::logic_error("Hdf5Writer::open called twice");
  const h5::QuietErrors quiet;
  auto impl = std::make_unique<Impl>();
  impl->chunk = chunk_rows_;
  const std::string partial = path_.string() + ".partial";
  impl->file = h5::checked(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                           "creating " + partial);
  const hid_t file = impl->file.get();
  h5::write_attribute(file, "format", std::string(h5::kFormat));
  h5::write_attribute(file, "version", h5::kFormatVersion);

  {  // names in registration order: HDF5 itself lists group members alphabetically
    const h5::Handle type = h5::string_type();
    const hsize_t n = signals.size();
    const h5::Handle space = h5::checked(H5Screate_simple(1, &n, nullptr), H5Sclose, "dataspace");
    const h5::Handle names = h5::checked(H5Dcreate2(file, h5::kNamesDataset, type.get(), space.get(),
                                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                         H5Dclose, "creating signal_names");
    std::vector<const char*> ptrs;
    for (const auto& s : signals) ptrs.push_back(s.name.c_str());
    if (n > 0)
      h5::checked(H5Dwrite(names.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()),
                  "writing signal_names");
  }

  for (const auto& s : signals) {
    impl->signals.push_back(create_series(file, h5::signal_path(s.name), chunk_rows_));
    const hid_t ds = impl->signals.back().dataset.get();
    h5::write_attribute(ds, "unit", s.unit);
    h5::write_attribute(ds, "decimation", s.decimation);
    if (!s.description.empty()) h5::write_attribute(ds, "description", s.description);
    h5::write_attribute(ds, "time", h5::time_path(s.decimation));
    impl->decimation.push_back(s.decimation);
    if (std::find(impl->time_decimation.begin(), impl->time_decimation.end(), s.decimation) ==
        impl->time_decimation.end())
      impl->time_decimation.push_back(s.decimation);
  }
  std::sort(impl->time_decimation.begin(), impl->time_decimation.end());
  for (int d : impl->time_decimation) {
    impl->times.push_back(create_series(file, h5::time_path(d), chunk_rows_));
    h5::write_attribute(impl->times.back().dataset.get(), "unit", std::string("s"));
  }
  impl_ = std::move(impl);
}

void Hdf5Writer::write(const RowView& row) {
  if (!impl_ || closed_) throw std::logic_error("Hdf5Writer::write outside open()..close()");
  if (row.values.size() != impl_->signals.size()) throw std::invalid_argument("Hdf5Writer::write: row width changed");
  for (std::size_t g = 0; g < impl_->times.size(); ++g)
    if (row.tick % impl_->time_decimation[g] == 0) impl_->push(impl_->times[g], row.time_s);
  for (std::size_t i = 0; i < impl_->signals.size(); ++i)
    if (row.tick % impl_->decimation[i] == 0) impl_->push(impl_->signals[i], row.values[i]);
}

void Hdf5Writer::close() {
  if (closed_ || !impl_) return;
  const h5::QuietErrors quiet;
  for (auto& s : impl_->signals) flush(s);
  for (auto& s : impl_->times) flush(s);
  impl_->signals.clear();
  impl_->times.clear();
  const bool ok = impl_->file.reset();
  impl_.reset();
  if (!ok) throw RunError("HDF5: closing " + path_.string() + ".partial failed");
  std::error_code ec;
  std::filesystem::rename(path_.string() + ".partial", path_, ec);
  if (ec) throw RunError("cannot rename " + path_.string() + ".partial: " + ec.message());
  closed_ = true;
}

}  // namespace blaberus::record
