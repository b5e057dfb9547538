#pragma once
//! Small text helpers shared by the scene parser and writer (internal to granmix_scene).
#include "scene/number_text.hpp"
#include "scene/toml.hpp"

#include <string>

namespace granmix::scene_detail {

//! A node as the user would have written it, for error messages.
std::string show(const toml::node& n);

}  // namespace granmix::scene_detail
