#include "record/hdf5_util.h"

#include <fmt/format.h>

#include "common/errors.h"

namespace blaberus::record::h5 {

std::string signal_path(std::string_view signal_name) {
  std::string p = "/signals/";
  for (char c : signal_name) p += c == '.' ? '/' : c;
  return p;
}

std::string time_path(int decimation) { return fmt::format("/time/decimation_{}", decimation); }

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

bool Handle::reset() {
  bool ok = true;
  if (id_ >= 0 && closer_) ok = closer_(id_) >= 0;
  id_ = H5I_INVALID_HID;
  return ok;
}

Handle checked(hid_t id, Handle::Closer closer, const std::string& what) {
  if (id < 0) throw RunError("HDF5: " + what + " failed");
  return Handle(id, closer);
}

void checked(herr_t status, const std::string& what) {
  if (status < 0) throw RunError("HDF5: " + what + " failed");
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

Handle string_type() {
  Handle t = checked(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  checked(H5Tset_size(t.get(), H5T_VARIABLE), "string type size");
  checked(H5Tset_cset(t.get(), H5T_CSET_UTF8), "string type charset");
  return t;
}

void write_attribute(hid_t object, const char* name, const std::string& value) {
  const Handle type = string_type();
  const Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  const Handle attr = checked(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                              H5Aclose, fmt::format("creating attribute '{}'", name));
  const char* p = value.c_str();
  checked(H5Awrite(attr.get(), type.get(), &p), fmt::format("writing attribute '{}'", name));
}

void write_attribute(hid_t object, const char* name, int value) {
  const Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  const Handle attr = checked(H5Acreate2(object, name, H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                              H5Aclose, fmt::format("creating attribute '{}'", name));
  checked(H5Awrite(attr.get(), H5T_NATIVE_INT, &value), fmt::format("writing attribute '{}'", name));
}

std::optional<std::string> read_string_attribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return std::nullopt;
  const Handle attr = checked(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, "opening attribute");
  const Handle file_type = checked(H5Aget_type(attr.get()), H5Tclose, "attribute type");
  if (H5Tget_class(file_type.get()) != H5T_STRING) return std::nullopt;
  if (H5Tis_variable_str(file_type.get()) > 0) {
    const Handle type = string_type();
    char* p = nullptr;
    if (H5Aread(attr.get(), type.get(), &p) < 0 || !p) return std::nullopt;
    std::string s(p);
    H5free_memory(p);
    return s;
  }
  // Fixed-length strings, as other tools may write them.
  const std::size_t n = H5Tget_size(file_type.get());
  std::string s(n, '\0');
  const Handle type = checked(H5Tcopy(file_type.get()), H5Tclose, "string type");
  if (H5Aread(attr.get(), type.get(), s.data()) < 0) return std::nullopt;
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

std::optional<int> read_int_attribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return std::nullopt;
  const Handle attr = checked(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, "opening attribute");
  const Handle type = checked(H5Aget_type(attr.get()), H5Tclose, "attribute type");
  if (H5Tget_class(type.get()) != H5T_INTEGER) return std::nullopt;
  int v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_INT, &v) < 0) return std::nullopt;
  return v;
}

}  // namespace blaberus::record::h5
