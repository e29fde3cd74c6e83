#pragma once
// Internal to record/: RAII for HDF5 C API handles, the layout of signals.h5, and attribute
// helpers shared by the HDF5 writer and reader. Keeps hdf5.h out of the public headers.
//
// Layout of signals.h5 (format "blaberus-signals", version 1):
//   /signal_names              1-D variable-length strings, signal names in registration order
//   /signals/leg/RF/alpha/q    1-D float64, extendable, chunked; attributes unit, decimation, time
//   /time/decimation_<k>       1-D float64 sample times [s] of the signals with decimation k
#include <hdf5.h>

#include <optional>
#include <string>
#include <string_view>

namespace blaberus::record::h5 {

inline constexpr const char* kFormat = "blaberus-signals";
inline constexpr int kFormatVersion = 1;
inline constexpr const char* kNamesDataset = "/signal_names";

std::string signal_path(std::string_view signal_name);  // "leg.RF.q" -> "/signals/leg/RF/q"
std::string time_path(int decimation);                   // 5 -> "/time/decimation_5"

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  // Closes now; returns false if HDF5 reported an error (which matters for files: data lost).
  bool reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Wraps a new id, throwing RunError("<what> failed") if HDF5 returned an error.
Handle checked(hid_t id, Handle::Closer closer, const std::string& what);
void checked(herr_t status, const std::string& what);

// HDF5 prints its error stack to stderr by default; we report errors ourselves, so it is
// silenced for the scope (per thread in the thread-safe build Debian ships).
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

Handle string_type();  // variable-length UTF-8, what h5py reads as str
void write_attribute(hid_t object, const char* name, const std::string& value);
void write_attribute(hid_t object, const char* name, int value);
std::optional<std::string> read_string_attribute(hid_t object, const char* name);
std::optional<int> read_int_attribute(hid_t object, const char* name);

}  // namespace blaberus::record::h5
