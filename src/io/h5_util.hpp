#pragma once
//! Internal helpers over the HDF5 C API: owning handles, error capture and the few
//! dataset/attribute operations the writer and the reader share. Not part of the public API.
#include <io/io_error.hpp>

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace granmix::h5 {

//! Owns one HDF5 identifier and closes it with the matching H5?close function.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  //! Closes now; returns the close status so callers that care (file close) can report it.
  herr_t reset() {
    herr_t status = 0;
    if (id_ >= 0 && closer_ != nullptr) status = closer_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

//! Turns off HDF5's automatic error-stack printing while alive (restoring the previous
//! handler afterwards): granmix reports failures itself, through IoError.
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

//! Reads and clears HDF5's error stack: "outermost description: innermost description".
std::string take_error_stack();

//! Throws IoError("<action> '<path>': <HDF5's reason>").
[[noreturn]] void fail(const std::string& path, const std::string& action);
//! Throws IoError("<action> '<path>': <reason>") for failures found by granmix itself.
[[noreturn]] void fail_with(const std::string& path, const std::string& action, const std::string& reason);

inline hid_t check(hid_t id, const std::string& path, const std::string& action) {
  if (id < 0) fail(path, action);
  return id;
}
inline void check_status(herr_t status, const std::string& path, const std::string& action) {
  if (status < 0) fail(path, action);
}

//! File access list shared by writer and readers: no file locking, so that a reader
//! (h5py, ParaView) can open the file while a run writes it; the writer flushes after every
//! snapshot so such a reader sees a consistent file. Strong close so nothing leaks.
Handle file_access_list(const std::string& path);
//! Opens an existing file (H5F_ACC_RDONLY or H5F_ACC_RDWR) with checks that give a clear
//! reason for the common failures: missing, not a regular file, not HDF5, truncated.
Handle open_file(const std::string& path, unsigned flags);

Handle open_group(hid_t loc, const std::string& name, const std::string& path);
Handle open_dataset(hid_t loc, const std::string& name, const std::string& path);
bool link_exists(hid_t loc, const std::string& name);
bool attribute_exists(hid_t loc, const std::string& name);
//! Link names of a group, in creation order where the group tracks it, else by name.
std::vector<std::string> link_names(hid_t group, const std::string& path);

//! Shape of a dataset.
std::vector<hsize_t> dataset_dims(hid_t dataset, const std::string& path, const std::string& what);
//! Type class of a dataset's elements (H5T_FLOAT, H5T_INTEGER, ...).
H5T_class_t dataset_class(hid_t dataset, const std::string& path, const std::string& what);

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value, const std::string& path);
void write_double_attribute(hid_t loc, const std::string& name, double value, const std::string& path);
void write_int_attribute(hid_t loc, const std::string& name, long long value, const std::string& path);
std::string read_string_attribute(hid_t loc, const std::string& name, const std::string& path,
                                  const std::string& where);
double read_double_attribute(hid_t loc, const std::string& name, const std::string& path, const std::string& where);
long long read_int_attribute(hid_t loc, const std::string& name, const std::string& path, const std::string& where);
//! A 1-D float64 attribute of `count` values (replacing one of the same name), and its reader,
//! which checks that it holds exactly `count` numbers.
void write_double_array_attribute(hid_t loc, const std::string& name, const double* values, std::size_t count,
                                  const std::string& path);
std::vector<double> read_double_array_attribute(hid_t loc, const std::string& name, std::size_t count,
                                                const std::string& path, const std::string& where);

//! Writes a whole contiguous dataset of the given shape (float64 or int64 by mem_type).
void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                   const std::vector<hsize_t>& dims, const void* data, const std::string& path);

}  // namespace granmix::h5
