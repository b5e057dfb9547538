#pragma once
//! Numbers and strings as a scene file writes them, for messages and generated scene text.
//! Free of toml++ and Kokkos: any file may use it (toml_text.hpp adds the helpers on toml nodes).

#include <string>

namespace granmix::scene_detail {

//! Shortest text that reads back as exactly x, and is a TOML float ("3.0", not "3").
std::string format_double(double x);
//! A TOML basic string with the needed escapes.
std::string quote(const std::string& s);

}  // namespace granmix::scene_detail
