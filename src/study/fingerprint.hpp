#pragma once
//! A stable 64-bit fingerprint of bytes (FNV-1a), as 16 hex digits: to notice change (a scene,
//! a settled bed), not for security.
#include <cstddef>
#include <string>

namespace granmix::study {

std::string fingerprint_of(const std::string& text);
std::string fingerprint_of(const void* bytes, std::size_t size, std::string seed = {});

}  // namespace granmix::study
