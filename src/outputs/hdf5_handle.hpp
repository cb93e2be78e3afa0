#pragma once
// Owning handles for the HDF5 library's identifiers, and its errors as exceptions: the library's
// own error stack is not printed (swarmbox says what failed, naming the file).
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace swarmbox::hdf5 {

/// Closes an identifier with the function of its kind (H5Fclose, H5Dclose, ...).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now; returns false when closing failed (a file's last writes, for one).
  bool reset() {
    if (id_ < 0) return true;
    const bool ok = close_(std::exchange(id_, H5I_INVALID_HID)) >= 0;
    return ok;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

/// Silences the library's printing of its error stack (idempotent).
inline void quiet_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

/// `id` when it is valid; otherwise throws std::runtime_error("what").
inline hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error(what);
  return id;
}
inline void checked(herr_t status, const char* what, const std::string& file) {
  if (status < 0) throw std::runtime_error(file + ": " + what);
}

}  // namespace swarmbox::hdf5
