#pragma once
// Shared bits of the scene tests.
#include "scene/input_error.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace granmix::test {

//! The smallest valid scene: only the required tables and keys.
inline const char* kMinimalScene = R"(
[domain]
min = [0, 0, 0]
max = [1, 2, 3]

[particles]
count = 10
radius_min = 0.01
radius_max = 0.02

[material]
density = 1000
youngs_modulus = 1e6
poisson_ratio = 0.25
shear_modulus = 4e5
damping_normal = 10
damping_tangential = 20
friction = 0.3
)";

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string scenes_dir() { return GRANMIX_SCENES_DIR; }
inline std::string scratch(const std::string& name) { return std::string(GRANMIX_SCENE_SCRATCH) + "/" + name; }

//! Runs f, expects an InputError with this key whose message names it; returns the message.
template <class F>
std::string expect_input_error(F&& f, const std::string& key) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("scene error: ", 0), 0u) << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError for " << key << ", got: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError for " << key << ", nothing thrown";
  return "";
}

}  // namespace granmix::test
