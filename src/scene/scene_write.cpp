// The scene writer (to_toml), equality and the built-in paper scene.
#include "scene.hpp"
#include "scene_keys.hpp"
#include "toml_text.hpp"

#include "paper_scene_text.hpp"  // generated from apps/scenes/paper.toml

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace granmix {

namespace scene_detail {

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  // Shortest round-trip form: reads back bit for bit.
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += esc;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string show(const toml::node& n) {
  if (const auto* v = n.as_string()) return quote(v->get());
  if (const auto* v = n.as_integer()) return std::to_string(v->get());
  if (const auto* v = n.as_floating_point()) return format_double(v->get());
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + show((*a)[i]);
    return out + "]";
  }
  if (n.is_table()) return "(a table)";
  return "(a date/time)";
}

}  // namespace scene_detail

const char* to_string(NormalLaw law) { return law == NormalLaw::hooke ? "hooke" : "hertz"; }
const char* to_string(Distribution d) { return d == Distribution::uniform ? "uniform" : "uniform_volume"; }
const char* to_string(IntegratorScheme s) { return s == IntegratorScheme::verlet ? "verlet" : "gear6"; }
const char* to_string(TangentialStart t) { return t == TangentialStart::touch ? "touch" : "step"; }
const char* to_string(DtCheck c) { return c == DtCheck::refuse ? "refuse" : c == DtCheck::warn ? "warn" : "off"; }
const char* to_string(MixingClasses c) { return c == MixingClasses::median ? "median" : "y_classes"; }
const char* to_string(LaceyBasis b) { return b == LaceyBasis::volume ? "volume" : "count"; }

std::string to_toml(const Scene& s) {
  std::string out = "# granmix scene, resolved (every default filled in)\n";
  const char* table = nullptr;
  for (const scene_detail::SceneKey& k : scene_detail::scene_key_table()) {
    const std::optional<std::string> value = k.write(s);
    if (!value) continue;
    if (!table || std::string_view(table) != k.table) out += "\n[" + std::string(table = k.table) + "]\n";
    out += std::string(k.key) + " = " + *value + "\n";
  }
  return out;
}

bool operator==(const Scene& a, const Scene& b) {
  const auto& keys = scene_detail::scene_key_table();
  return std::all_of(keys.begin(), keys.end(), [&](const scene_detail::SceneKey& k) { return k.same(a, b); });
}

std::string_view paper_scene_text() {
  return {scene_detail::kPaperSceneText, sizeof(scene_detail::kPaperSceneText) - 1};
}

Scene default_scene(const std::vector<std::string>& overrides) {
  return parse_scene(std::string(paper_scene_text()), overrides, "<built-in paper scene>");
}

}  // namespace granmix
