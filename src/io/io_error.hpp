#pragma once
//! The one exception type of granmix_io: every failure to read or write a file (missing,
//! unwritable, truncated, not HDF5, wrong layout, disk full) surfaces as an IoError whose
//! message names the file and the reason, so callers can report it without HDF5 knowledge.
#include <stdexcept>
#include <string>

namespace granmix {

class IoError : public std::runtime_error {
 public:
  IoError(std::string path, const std::string& message) : std::runtime_error(message), path_(std::move(path)) {}
  //! The file the failed operation was about.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace granmix
