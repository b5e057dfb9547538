// FNV-1a fingerprints (see fingerprint.hpp).
#include "study/fingerprint.hpp"

#include <cstdint>
#include <cstdio>

namespace granmix::study {

namespace {
std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}
std::uint64_t fnv(const unsigned char* p, std::size_t n, std::uint64_t h) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}
constexpr std::uint64_t kOffset = 1469598103934665603ull;
}  // namespace

std::string fingerprint_of(const std::string& text) {
  return hex(fnv(reinterpret_cast<const unsigned char*>(text.data()), text.size(), kOffset));
}

std::string fingerprint_of(const void* bytes, std::size_t size, std::string seed) {
  const std::uint64_t h = fnv(reinterpret_cast<const unsigned char*>(seed.data()), seed.size(), kOffset);
  return hex(fnv(static_cast<const unsigned char*>(bytes), size, h));
}

}  // namespace granmix::study
