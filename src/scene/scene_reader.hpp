#pragma once
//! Typed, range-checked access to a scene document (internal to granmix_scene): what the key
//! table's entries (scene_keys.cpp) read a key's value with. Every failure throws InputError
//! with a message that names the key, the value given, the rule, and where the key came from
//! (the file, or the override that set it).
#include "input_error.hpp"
#include "toml_text.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace granmix::scene_detail {

//! "allowed: a, b, c", with "; did you mean 'b'?" where `given` is a close misspelling of one.
std::string allowed_list(const std::vector<const char*>& names, const std::string& given);

class SceneReader {
 public:
  //! overridden: key ("table.key") -> the override's text, for the messages.
  SceneReader(const toml::table& root, std::string origin, std::map<std::string, std::string> overridden)
      : root_(root), origin_(std::move(origin)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const std::string& key, const toml::node* value, const std::string& what) const;
  //! Fails with `rule` (and the key's value, where the document has it) unless ok.
  void check(bool ok, const std::string& t, const std::string& k, const std::string& rule) const {
    if (!ok) fail(t + "." + k, find(t, k), rule);
  }

  const toml::table* table(const std::string& t) const { return root_[t].as_table(); }
  const toml::node* find(const std::string& t, const std::string& k) const {
    const toml::table* tab = table(t);
    return tab ? tab->get(k) : nullptr;
  }
  bool has(const std::string& t, const std::string& k) const { return find(t, k) != nullptr; }
  //! The key's node; fails "missing (required)" where the document has none.
  const toml::node* node(const std::string& t, const std::string& k) const;
  bool overridden(const std::string& key) const { return overridden_.count(key) != 0; }

  // The value of a key the document must have (else "missing (required)"), of one type.
  double number(const std::string& t, const std::string& k) const;  //!< finite; an integer is taken
  std::int64_t integer(const std::string& t, const std::string& k) const;
  std::string text(const std::string& t, const std::string& k) const;
  bool boolean(const std::string& t, const std::string& k) const;  //!< true or false
  //! One of `names`: its index.
  std::size_t choice(const std::string& t, const std::string& k, const std::vector<const char*>& names) const;
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& t, const std::string& k) const {
    const toml::node* n = node(t, k);
    const auto* a = n->as_array();
    const std::string shape = "expected an array of " + std::to_string(N) + " numbers";
    if (!a || a->size() != N) fail(t + "." + k, n, shape);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      const toml::node& e = (*a)[i];
      if (!e.is_number()) fail(t + "." + k, n, shape);
      out[i] = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
      if (!std::isfinite(out[i])) fail(t + "." + k, n, "every element must be finite");
    }
    return out;
  }

 private:
  //! Where a key came from: an override (also one that created the key's table) or the text.
  std::string where(const std::string& key) const;

  const toml::table& root_;
  std::string origin_;
  std::map<std::string, std::string> overridden_;
};

}  // namespace granmix::scene_detail
