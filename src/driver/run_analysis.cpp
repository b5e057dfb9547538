// P_B of a finished run and `granmix analyze` (see run_analysis.hpp).
#include "driver/run_analysis.hpp"

#include "driver/run_results.hpp"

#include <analysis/mixing.hpp>
#include <analysis/stroke_ends.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>
#include <io/summary.hpp>
#include <scene/input_error.hpp>
#include <scene/scene.hpp>
#include <scene/number_text.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <variant>
#include <initializer_list>
#include <stdexcept>

namespace granmix {

void write_stroke_end_summary(const std::string& path, const analysis::StrokeEndAverage& a) {
  write_summary(path, stroke_end_attributes(a));
}

SummaryAttributes stroke_end_attributes(const analysis::StrokeEndAverage& a) {
  const std::string x = kWithoutStrokeEnds;
  return SummaryAttributes{{"P_B" + x, a.without.P_B},
                           {"P_B_x" + x, a.without.P_B_x},
                           {"P_B_y" + x, a.without.P_B_y},
                           {"P_B_z" + x, a.without.P_B_z},
                           {"P_B_with_stroke_ends", a.full.P_B},
                           {"exclude_stroke_ends", a.half_width},
                           {"kept_time" + x, a.kept_time},
                           {"window" + x, std::vector<double>{a.full.t1, a.full.t2}},
                           {"samples" + x, static_cast<long long>(a.without.samples)},
                           {"stroke_ends", static_cast<long long>(a.stroke_ends)}};
}

std::optional<analysis::StrokeEndAverage> stroke_end_average(const std::string& path, const Scene& scene,
                                                             std::array<double, 2> window, double half_width,
                                                             std::string* note) {
  const std::vector<double> t = read_timeseries(path, "t");
  const std::vector<double> px = read_timeseries(path, "Pi_x"), py = read_timeseries(path, "Pi_y"),
                            pz = read_timeseries(path, "Pi_z");
  auto skip = [note](const std::string& why) {
    if (note) *note = why;
    return std::nullopt;
  };
  for (const auto* column : {&px, &py, &pz})
    for (double value : *column)
      if (!std::isfinite(value)) return skip("the /timeseries Pi columns hold NaN (no analysis for this scene)");
  if (t.size() < 2) return skip("fewer than 2 time-series rows");
  const double t1 = std::max(window[0], t.front()), t2 = std::min(window[1], t.back());
  if (!(t2 > t1)) return skip("the window does not overlap the run's time");
  try {
    return analysis::time_averaged_without_stroke_ends(t, px, py, pz, t1, t2, analysis::bar_schedule(scene),
                                                       half_width);
  } catch (const std::invalid_argument& e) {
    return skip(e.what());
  }
}

std::optional<analysis::TimeAverage> write_timeseries_summary(const std::string& path, const Scene& scene,
                                                              std::string* note) {
  const std::vector<double> t = read_timeseries(path, "t");
  const std::vector<double> px = read_timeseries(path, "Pi_x"), py = read_timeseries(path, "Pi_y"),
                            pz = read_timeseries(path, "Pi_z");
  auto skip = [note](const std::string& why) {
    if (note) *note = "no /summary: " + why;
    return std::nullopt;
  };
  for (const auto* column : {&px, &py, &pz})
    for (double value : *column)
      if (!std::isfinite(value)) return skip("the Pi columns hold NaN (no analysis for this scene)");
  if (t.size() < 2) return skip("fewer than 2 time-series rows");
  const std::array<double, 2> window = scene.analysis.window;
  // Clipped to the rows: time_averaged clips too, but needs 2 samples inside the window.
  const double t1 = std::max(window[0], t.front()), t2 = std::min(window[1], t.back());
  if (!(t2 > t1)) return skip("analysis.window does not overlap the run's time");
  analysis::TimeAverage p;
  try {
    p = analysis::time_averaged(t, px, py, pz, t1, t2);
  } catch (const std::invalid_argument& e) {
    return skip(e.what());
  }
  // Everything in one write, P_B last: a /summary with P_B (what marks a finished run) holds
  // all the rest too, whenever the process stops.
  SummaryAttributes all{{"P_B_x", p.P_B_x},
                        {"P_B_y", p.P_B_y},
                        {"P_B_z", p.P_B_z},
                        {"t1", p.t1},
                        {"t2", p.t2},
                        {"window", std::vector<double>(window.begin(), window.end())},
                        {"samples", static_cast<long long>(p.samples)},
                        {"source", std::string("timeseries")}};
  const SummaryAttributes results = run_results(path, scene, p);
  all.insert(all.end(), results.begin(), results.end());
  if (scene.analysis.exclude_stroke_ends > 0) {
    std::string why;
    if (const auto a = stroke_end_average(path, scene, window, scene.analysis.exclude_stroke_ends, &why)) {
      const SummaryAttributes without = stroke_end_attributes(*a);
      all.insert(all.end(), without.begin(), without.end());
    } else if (note) {
      *note = "no P_B without the stroke ends: " + why;
    }
  }
  all.push_back({"P_B", p.P_B});
  write_summary(path, all);
  return p;
}

namespace {

//! The run's P_B stroke by stroke and its error from the strokes (run_results.hpp): from /summary,
//! or, for a file of an older granmix without them, computed from its rows (not written: the
//! file's /summary stays the run's own).
void print_strokes(const std::string& file, const Scene& scene, const analysis::TimeAverage& run, std::ostream& out) {
  std::map<std::string, std::vector<double>> value;
  const char* names[] = {"P_B_per_stroke",        "stroke_t1",      "stroke_t2",  "bar_stalled_per_stroke",
                         "bar_travel_per_stroke", "P_B_stroke_sem", "P_B_strokes"};
  for (const char* n : names)
    if (const auto v = read_summary_array(file, n)) value[n] = *v;
  const bool computed = !value.count("P_B_per_stroke") && scene.stirrer && scene.stirrer->stroke > 0;
  if (computed)
    for (const SummaryAttribute& a : run_results(file, scene, run)) {
      if (const auto* v = std::get_if<std::vector<double>>(&a.value)) value[a.name] = *v;
      if (const auto* d = std::get_if<double>(&a.value)) value[a.name] = {*d};
    }
  auto at = [&](const char* n, std::size_t k) {
    const auto it = value.find(n);
    return it == value.end() || k >= it->second.size() ? NAN : it->second[k];
  };
  const auto p_b = value.find("P_B_per_stroke");
  if (p_b == value.end() || p_b->second.empty()) {
    out << "  no complete stroke of the bar in the run's window: no P_B per stroke\n";
    return;
  }
  const std::size_t n = p_b->second.size();
  char line[256];
  std::snprintf(line, sizeof line,
                "  P_B per stroke (%zu complete strokes; P_B over them %.4f +- %.4f cm/s, the error from the strokes "
                "as blocks%s):\n",
                n, 100 * at("P_B_strokes", 0), 100 * at("P_B_stroke_sem", 0),
                computed ? "; computed from this file's rows" : "");
  out << line;
  std::snprintf(line, sizeof line, "  %6s %9s %9s %11s %12s %11s\n", "stroke", "t1 [s]", "t2 [s]", "P_B [cm/s]",
                "bar stalled", "travel [m]");
  out << line;
  for (std::size_t k = 0; k < n; ++k) {
    std::snprintf(line, sizeof line, "  %6zu %9.4g %9.4g %11.4f %11.1f%% %11.4f\n", k, at("stroke_t1", k),
                  at("stroke_t2", k), 100 * p_b->second[k], 100 * at("bar_stalled_per_stroke", k),
                  at("bar_travel_per_stroke", k));
    out << line;
  }
}

}  // namespace

const std::vector<MixingIndexOption>& mixing_index_options() {
  static const std::vector<MixingIndexOption> options{
      {"analysis.mixing_classes", nullptr, true, "SPLIT",
       "The two size classes of Lacey and NNM: median or y_classes (default: the scene's analysis.mixing_classes)"},
      {"analysis.lacey_cell", "analysis.lacey", false, "C",
       "Lacey's sample cell edge in largest particle diameters (default: the scene's analysis.lacey_cell)"},
      {"analysis.lacey_fraction", "analysis.lacey", true, "BASIS",
       "Lacey's cell fraction by volume or count (default: the scene's analysis.lacey_fraction)"},
      {"analysis.lacey_min_count", "analysis.lacey", false, "N",
       "Lacey's least particles per sample cell (default: the scene's analysis.lacey_min_count)"},
      {"analysis.neighbours", "analysis.nearest_neighbour", false, "K",
       "Nearest neighbours per particle of NNM (default: the scene's analysis.neighbours)"}};
  return options;
}

std::string option_name(const MixingIndexOption& option) {
  const std::string key = option.key;
  std::string name = "--" + key.substr(key.find('.') + 1);
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

std::vector<std::pair<std::string, std::string>> analysis_overrides(const AnalyzeOptions& o) {
  std::vector<std::pair<std::string, std::string>> set;
  for (const auto& [option, value] : o.mixing_index_values) {
    const std::string name = option_name(*option);
    set.emplace_back(name, std::string(option->key) + "=" + (option->text ? scene_detail::quote(value) : value));
    if (option->index_switch) set.emplace_back(name, std::string(option->index_switch) + "=true");
  }
  return set;
}

int analyze_job(const AnalyzeOptions& o, std::ostream& out) {
  if (o.window) {
    const auto& w = *o.window;
    if (!std::isfinite(w[0]) || !std::isfinite(w[1]) || w[0] < 0 || !(w[1] > w[0]))
      throw InputError("analyze", "analyze: --window T1 T2 needs finite 0 <= T1 < T2");
  }
  if (o.rv && (!std::isfinite(*o.rv) || !(*o.rv > 0)))
    throw InputError("analyze", "analyze: --rv must be a finite length > 0 [m]");
  analysis::AnalysisResult r;
  Scene scene;
  std::string stored;
  // Runs `run`, its failures as analyze's bad input.
  const auto as_analyze_error = [&o](const auto& run) {
    try {
      run();
    } catch (const IoError& e) {
      throw InputError("analyze", std::string("analyze: ") + e.what());
    } catch (const InputError& e) {
      throw InputError("analyze", "analyze: " + o.file + ": the stored scene: " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError("analyze", "analyze: " + o.file + ": " + e.what());
    }
  };
  as_analyze_error([&] {
    stored = read_root_string_attribute(o.file, "scene");
    scene = parse_scene(stored, {}, o.file + ":/scene");
  });
  // Each option alone against the stored scene, so that a bad value names its option.
  std::vector<std::string> overrides;
  for (const auto& [option, text] : analysis_overrides(o)) {
    try {
      parse_scene(stored, {text}, o.file + ":/scene");
    } catch (const InputError& e) {
      throw InputError(option, "analyze: " + option + ": " + e.what());
    }
    overrides.push_back(text);
  }
  as_analyze_error([&] { r = analysis::analyze_file(o.file, o.window, o.rv, overrides); });
  const Scene analysed = parse_scene(stored, overrides, o.file + ":/scene");  // the keys the indices used
  // --exclude-stroke-ends, or the scene's analysis.exclude_stroke_ends: checked, and computed
  // from the run's rows, before anything is written.
  const double h = o.exclude_stroke_ends.value_or(scene.analysis.exclude_stroke_ends);
  std::optional<analysis::StrokeEndAverage> strokes;
  std::string strokes_note;
  if (o.exclude_stroke_ends || h > 0) {
    const std::string key = o.exclude_stroke_ends ? "--exclude-stroke-ends" : "analysis.exclude_stroke_ends";
    const std::string given = "analyze: " + key + " = " + scene_detail::format_double(h) + " s";
    if (!scene.stirrer || !(scene.stirrer->stroke > 0))
      throw InputError(key, given + ": " + o.file + "'s scene has no moving stirrer, so no stroke ends");
    const double limit = 0.25 * scene.stirrer->period;
    if (!std::isfinite(h) || !(h >= 0) || !(h < limit))
      throw InputError(key, given + ": must be in [0, stirrer.period / 4) = [0, " + scene_detail::format_double(limit) +
                                ") s (the half-width of the interval left out around each stroke end)");
    try {
      strokes = stroke_end_average(o.file, scene, r.window, h, &strokes_note);
    } catch (const IoError& e) {
      throw InputError("analyze", std::string("analyze: ") + e.what());
    }
    if (!strokes && o.exclude_stroke_ends)
      throw InputError(key, given + ": " + o.file + ": no P_B without the stroke ends: " + strokes_note);
  }
  analysis::write_analysis(o.file, r);
  if (strokes) write_stroke_end_summary(o.file, *strokes);

  const auto& s = r.series;
  const auto& p = r.summary;
  char line[256];
  out << "granmix analyze " << o.file << ": " << s.size() << " snapshots, R_V = " << r.params.rv << " m\n";
  if (const auto run = read_run_summary(o.file)) {
    std::snprintf(line, sizeof line,
                  "  P_B = %.4f cm/s   (x %.4f, y %.4f, z %.4f cm/s): the run's, from /timeseries over [%g, %g] s\n",
                  100 * run->P_B, 100 * run->P_B_x, 100 * run->P_B_y, 100 * run->P_B_z, run->t1, run->t2);
    out << line;
    print_strokes(o.file, scene, *run, out);
  } else {
    out << "  the run's P_B: none in /summary (the run did not finish, or its scene has no analysis)\n";
  }
  std::snprintf(line, sizeof line, "  window [%g, %g] s requested, [%g, %g] s used (%zu snapshots)\n", r.window[0],
                r.window[1], p.t1, p.t2, p.samples);
  out << line;
  std::snprintf(line, sizeof line, "  P_B from the snapshots = %.4f cm/s   (x %.4f, y %.4f, z %.4f cm/s)\n",
                100 * p.P_B, 100 * p.P_B_x, 100 * p.P_B_y, 100 * p.P_B_z);
  out << line;
  if (strokes) {
    std::snprintf(line, sizeof line,
                  "  P_B without the stroke ends = %.4f cm/s, with them %.4f cm/s   (/timeseries over [%g, %g] s, "
                  "+-%g s around %zu stroke ends left out, %g s kept)\n",
                  100 * strokes->without.P_B, 100 * strokes->full.P_B, strokes->full.t1, strokes->full.t2,
                  strokes->half_width, strokes->stroke_ends, strokes->kept_time);
    out << line;
  } else if (h > 0) {
    out << "  no P_B without the stroke ends: " << strokes_note << "\n";
  }
  const analysis::AnalysisParams& a = r.params;
  out << "  mixing indices: classes " << (a.classes == analysis::ClassSplit::median ? "median" : "y_classes")
      << "; Lacey " << (a.lacey ? "" : "off (") << "cells of " << analysed.analysis.lacey_cell
      << " largest diameters, by " << (a.lacey_params.fraction == analysis::LaceyFraction::volume ? "volume" : "count")
      << ", at least " << a.lacey_params.min_count << " particles" << (a.lacey ? "" : ")") << "; NNM "
      << (a.nearest_neighbour ? "" : "off (") << a.neighbours << " neighbours" << (a.nearest_neighbour ? "" : ")")
      << "; Doucet "
      << (!a.doucet              ? "off"
          : r.position_reference ? "(position: against snapshot 000000 at t = 0)"
                                 : "(position: NaN, no snapshot at t = 0)")
      << "\n";
  std::snprintf(line, sizeof line, "  %10s %11s %9s %9s %9s %10s %8s %8s %10s %10s\n", "t [s]", "Pi [cm/s]", "Y_small",
                "Y_large", "Y_all", "H_PB [m]", "Lacey", "NNM", "D_radius", "D_position");
  out << line;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const analysis::StateAnalysis& m = s.rows[i];
    std::snprintf(line, sizeof line, "  %10.4g %11.4f %9.4f %9.4f %9.4f %10.5f %8.4f %8.4f %10.4f %10.4f\n", s.t[i],
                  100 * m.Pi, m.Y_small, m.Y_large, m.Y_all, m.H_PB, m.Lacey, m.NNM, m.Doucet_radius,
                  m.Doucet_position);
    out << line;
  }
  out << "wrote /analysis and the *_snapshots attributes of /summary" << (strokes ? " (and *_without_stroke_ends)" : "")
      << " to " << o.file << "; the run's own P_B in /summary is kept\n";
  return 0;
}

std::optional<analysis::TimeAverage> read_run_summary(const std::string& path) {
  const auto v = read_summary(path, {"P_B", "P_B_x", "P_B_y", "P_B_z", "t1", "t2"});
  if (!v) return std::nullopt;
  analysis::TimeAverage p;
  p.P_B = (*v)[0];
  p.P_B_x = (*v)[1];
  p.P_B_y = (*v)[2];
  p.P_B_z = (*v)[3];
  p.t1 = (*v)[4];
  p.t2 = (*v)[5];
  return p;
}

}  // namespace granmix
