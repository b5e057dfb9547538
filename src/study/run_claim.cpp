// A process's claim on one run of a study folder (see run_claim.hpp).
#include "study/run_claim.hpp"

#include <io/io_error.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace granmix::study {

RunClaim::RunClaim(const std::string& dir, const std::string& name) {
  const std::string claims = dir + "/.claims";
  std::filesystem::create_directories(claims);
  const std::string path = claims + "/" + name + ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError(path, "cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) {
    state_ = State::held;
    return;
  }
  const int err = errno;
  if (err == EWOULDBLOCK) {
    state_ = State::busy;
    ::close(fd_);
    fd_ = -1;
    return;
  }
  if (err == ENOLCK || err == ENOTSUP || err == EINVAL) {
    state_ = State::unchecked;
    return;
  }
  ::close(fd_);
  fd_ = -1;
  throw IoError(path, "cannot lock " + path + ": " + std::strerror(err));
}

RunClaim::~RunClaim() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the flock
}

RunClaim::RunClaim(RunClaim&& other) noexcept : fd_(other.fd_), state_(other.state_) { other.fd_ = -1; }

bool claimed_elsewhere(const std::string& dir, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::exists(dir + "/.claims/" + name + ".lock", ec)) return false;
  return RunClaim(dir, name).state() == RunClaim::State::busy;
}

const std::string& attempt_id() {
  static const std::string id = [] {
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') std::strcpy(host, "host");
    return std::string(host) + "-" + std::to_string(::getpid());
  }();
  return id;
}

}  // namespace granmix::study
