#pragma once
//! Small text helpers shared by the scene parser and writer (internal to granmix_scene).
#include "scene/toml.hpp"

#include <string>

namespace granmix::scene_detail {

//! Shortest text that reads back as exactly x, and is a TOML float ("3.0", not "3").
std::string format_double(double x);
//! A TOML basic string with the needed escapes.
std::string quote(const std::string& s);
//! A node as the user would have written it, for error messages.
std::string show(const toml::node& n);

}  // namespace granmix::scene_detail
