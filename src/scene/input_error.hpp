#pragma once
//! The error every CLI layer raises for bad input (scene, study file, command line, --initial
//! and --restart files); the CLI maps it to exit 2.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace granmix {

//! A bad input: the message names the key, the value given and what is allowed, e.g.
//!   scene error: material.friction = -0.2: must be >= 0 (in paper.toml)
//! key() is "table.key" (or "table", or "" for a TOML syntax error), or the option ("--restart").
struct InputError : std::runtime_error {
  InputError(std::string key, const std::string& message) : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

//! A number for messages: %g, 6 significant digits ("1e+308", not 309 digits).
inline std::string message_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace granmix
