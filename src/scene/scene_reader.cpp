// Typed access to a scene document (scene_reader.hpp).
#include "scene_reader.hpp"

#include <algorithm>

namespace granmix::scene_detail {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string allowed_list(const std::vector<const char*>& names, const std::string& given) {
  std::string out = "allowed: ";
  std::string best;
  std::size_t best_d = 3;  // suggest only close misspellings
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i ? ", " : "") + std::string(names[i]);
    const std::size_t d = edit_distance(given, names[i]);
    if (d < best_d) {
      best_d = d;
      best = names[i];
    }
  }
  if (!best.empty() && !given.empty()) out += "; did you mean '" + best + "'?";
  return out;
}

void SceneReader::fail(const std::string& key, const toml::node* value, const std::string& what) const {
  std::string msg = "scene error: " + key;
  if (value) msg += " = " + show(*value);
  msg += ": " + what;
  msg += where(key);
  throw InputError(key, msg);
}

const toml::node* SceneReader::node(const std::string& t, const std::string& k) const {
  const toml::node* n = find(t, k);
  if (!n) fail(t + "." + k, nullptr, "missing (required)");
  return n;
}

double SceneReader::number(const std::string& t, const std::string& k) const {
  const toml::node& n = *node(t, k);
  double x = 0;
  if (const auto* i = n.as_integer())
    x = static_cast<double>(i->get());
  else if (const auto* f = n.as_floating_point())
    x = f->get();
  else
    fail(t + "." + k, &n, "expected a number");
  if (!std::isfinite(x)) fail(t + "." + k, &n, "must be finite");
  return x;
}

std::int64_t SceneReader::integer(const std::string& t, const std::string& k) const {
  const toml::node* n = node(t, k);
  const auto* i = n->as_integer();
  if (!i) fail(t + "." + k, n, "expected an integer");
  return i->get();
}

std::string SceneReader::text(const std::string& t, const std::string& k) const {
  const toml::node* n = node(t, k);
  const auto* s = n->as_string();
  if (!s) fail(t + "." + k, n, "expected a string");
  return s->get();
}

bool SceneReader::boolean(const std::string& t, const std::string& k) const {
  const toml::node* n = node(t, k);
  const auto* b = n->as_boolean();
  if (!b) fail(t + "." + k, n, "expected true or false");
  return b->get();
}

std::size_t SceneReader::choice(const std::string& t, const std::string& k,
                                const std::vector<const char*>& names) const {
  const std::string v = text(t, k);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (v == names[i]) return i;
  fail(t + "." + k, find(t, k), allowed_list(names, v));
}

std::string SceneReader::where(const std::string& key) const {
  auto o = overridden_.find(key);
  if (o == overridden_.end())
    o = std::find_if(overridden_.begin(), overridden_.end(),
                     [&](const auto& kv) { return kv.first.compare(0, key.size() + 1, key + ".") == 0; });
  if (o != overridden_.end()) return " (from override '" + o->second + "')";
  return " (in " + origin_ + ")";
}

}  // namespace granmix::scene_detail
