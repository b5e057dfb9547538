// The study's tables (see summary_table.hpp).
#include "study/summary_table.hpp"

#include "study/ensemble_statistics.hpp"
#include "study/run_claim.hpp"

#include <driver/run_results.hpp>
#include <io/io_error.hpp>
#include <io/summary.hpp>
#include <scene/toml_text.hpp>

#include <scene/toml.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace granmix::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string number(double x, double scale = 1) {
  if (!std::isfinite(x)) return "";
  std::ostringstream s;
  s << std::setprecision(8) << x * scale;
  return s.str();
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

//! A scene value as a table cell: strings without quotes.
std::string value_text(const toml::table& scene, const std::string& key) {
  const toml::node_view<const toml::node> n = scene.at_path(key);
  if (!n) return "";
  if (const auto* s = n.as_string()) return s->get();
  return scene_detail::show(*n.node());
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& a : names) out += (out.empty() ? "" : ";") + a;
  return out;
}

//! A result as summary.csv shows it: velocities in cm/s.
struct ResultColumn {
  std::string field;  //!< the /summary attribute
  std::string name;   //!< the column
  double scale;
};

std::vector<ResultColumn> result_columns() {
  std::vector<ResultColumn> out;
  for (const RunResultField& f : run_result_fields()) {
    const bool velocity = std::string(f.unit) == "m/s";
    out.push_back({f.name, std::string(f.name) + (velocity ? "_cm_s" : ""), velocity ? 100.0 : 1.0});
  }
  out.push_back({"t1", "t1", 1});
  out.push_back({"t2", "t2", 1});
  return out;
}

//! One row of summary.csv, whatever it is of (a member or a setting).
struct Row {
  std::string run, setting, member, aliases;
  toml::table scene;
  std::map<std::string, double> value;                 //!< by /summary field: the member's, or the mean
  std::map<std::string, MemberStatistics> statistics;  //!< a setting row's
  std::string members, jammed, wall_seconds, exit_status, state, resumed;
};

struct Column {
  std::string name;
  std::function<std::string(const Row&)> cell;
};

//! The one list of summary.csv's columns.
std::vector<Column> columns_of(const StudyPlan& plan) {
  std::vector<Column> c;
  const bool ensembles = plan.ensembles;
  c.push_back({"run", [](const Row& r) { return r.run; }});
  if (ensembles) {
    c.push_back({"setting", [](const Row& r) { return r.setting; }});
    c.push_back({"member", [](const Row& r) { return r.member; }});
  }
  c.push_back({"aliases", [](const Row& r) { return r.aliases; }});
  for (const std::string& key : plan.parameter_keys)
    c.push_back({key, [key](const Row& r) { return value_text(r.scene, key); }});
  const std::vector<ResultColumn> results = result_columns();
  for (const ResultColumn& rc : results)
    c.push_back({rc.name, [rc](const Row& r) {
                   const auto v = r.value.find(rc.field);
                   return number(v == r.value.end() ? kNaN : v->second, rc.scale);
                 }});
  if (ensembles) {
    using Pick = double MemberStatistics::*;
    for (const auto& [suffix, pick] : std::vector<std::pair<std::string, Pick>>{
             {"_sem", &MemberStatistics::sem}, {"_min", &MemberStatistics::min}, {"_max", &MemberStatistics::max}})
      for (const ResultColumn& rc : results) {
        if (rc.field == "t1" || rc.field == "t2") continue;
        c.push_back({rc.name + suffix, [rc, pick = pick](const Row& r) {
                       const auto s = r.statistics.find(rc.field);
                       return s == r.statistics.end() ? std::string() : number(s->second.*pick, rc.scale);
                     }});
      }
    c.push_back({"members", [](const Row& r) { return r.members; }});
    c.push_back({"jammed", [](const Row& r) { return r.jammed; }});
  }
  c.push_back({"wall_seconds", [](const Row& r) { return r.wall_seconds; }});
  c.push_back({"exit_status", [](const Row& r) { return r.exit_status; }});
  c.push_back({"state", [](const Row& r) { return r.state; }});
  c.push_back({"resumed_from", [](const Row& r) { return r.resumed; }});
  return c;
}

std::string csv_text(const std::vector<Column>& columns, const std::vector<Row>& rows) {
  std::ostringstream csv;
  for (std::size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << csv_cell(columns[i].name);
  csv << "\n";
  for (const Row& r : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << csv_cell(columns[i].cell(r));
    csv << "\n";
  }
  return csv.str();
}

}  // namespace

std::optional<RunResults> read_run_results(const std::string& file) {
  std::vector<std::string> names;
  for (const ResultColumn& rc : result_columns()) names.push_back(rc.field);
  const auto v = read_summary(file, {"P_B"}, names);
  if (!v) return std::nullopt;
  RunResults r;
  for (std::size_t i = 0; i < names.size(); ++i) r.value[names[i]] = (*v)[i + 1];
  for (const char* a : {"stroke_index", "stroke_t1", "stroke_t2", "P_B_per_stroke", "Pi_mean_per_stroke",
                        "bar_stalled_per_stroke", "bar_travel_per_stroke"})
    if (const auto values = read_summary_array(file, a)) r.per_stroke[a] = *values;
  return r;
}

std::vector<std::string> summary_columns(const StudyPlan& plan) {
  std::vector<std::string> names;
  for (const Column& c : columns_of(plan)) names.push_back(c.name);
  return names;
}

void write_summary_csv(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status,
                       const std::string& path) {
  std::vector<std::optional<RunResults>> results(plan.runs.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i)
    if (is_finished(status[i].state)) results[i] = read_run_results(folder.result_file(i));
  auto member_row = [&](std::size_t i) {
    const PlannedRun& r = plan.runs[i];
    Row row;
    row.run = r.name;
    row.setting = r.setting;
    row.member = std::to_string(r.member);
    row.aliases = joined(r.aliases);
    row.scene = toml::parse(r.scene_toml);
    if (results[i]) row.value = results[i]->value;
    row.wall_seconds = number(status[i].marker.wall_seconds);
    row.exit_status = std::to_string(status[i].marker.exit_status);
    row.state = state_text(status[i].state);
    row.resumed = status[i].marker.resumed;
    return row;
  };
  std::vector<Row> rows;
  if (!plan.ensembles) {
    for (std::size_t i = 0; i < plan.runs.size(); ++i) rows.push_back(member_row(i));
  } else {
    for (const Setting& s : plan.settings) {
      std::vector<double> p_b;
      for (const std::size_t i : s.runs) p_b.push_back(results[i] ? results[i]->value.at("P_B") : kNaN);
      const std::vector<bool> jammed = jammed_members(p_b);
      Row setting;
      double wall = 0;
      std::size_t jammed_count = 0, finished = 0;
      for (std::size_t k = 0; k < s.runs.size(); ++k) {
        const std::size_t i = s.runs[k];
        if (plan.runs[i].setting == s.name) {  // a member shared with an earlier setting has its row there
          Row row = member_row(i);
          row.jammed = results[i] ? (jammed[k] ? "1" : "0") : "";
          rows.push_back(std::move(row));
        }
        jammed_count += jammed[k];
        finished += results[i].has_value();
        if (std::isfinite(status[i].marker.wall_seconds)) wall += status[i].marker.wall_seconds;
      }
      setting.run = s.name;
      setting.setting = s.name;
      setting.member = "all";
      setting.aliases = joined(s.aliases);
      setting.scene = toml::parse(plan.runs[s.runs.front()].scene_toml);
      for (const ResultColumn& rc : result_columns()) {
        std::vector<double> values;
        for (const std::size_t i : s.runs) values.push_back(results[i] ? results[i]->value.at(rc.field) : kNaN);
        const MemberStatistics st = member_statistics(values);
        setting.value[rc.field] = st.mean;
        setting.statistics[rc.field] = st;
      }
      setting.members = std::to_string(finished);
      setting.jammed = std::to_string(jammed_count);
      setting.wall_seconds = number(wall);
      setting.state = finished == s.runs.size()
                          ? "finished"
                          : std::to_string(finished) + " of " + std::to_string(s.runs.size()) + " finished";
      rows.push_back(std::move(setting));
    }
  }
  write_whole_file(path, csv_text(columns_of(plan), rows));
}

void write_strokes_csv(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status,
                       const std::string& path) {
  struct StrokeRow {
    const PlannedRun* run;
    std::size_t k;
    const RunResults* results;
  };
  auto at = [](const StrokeRow& s, const char* name, double scale = 1) {
    const auto a = s.results->per_stroke.find(name);
    return a == s.results->per_stroke.end() || s.k >= a->second.size() ? std::string() : number(a->second[s.k], scale);
  };
  const std::vector<std::pair<std::string, std::function<std::string(const StrokeRow&)>>> columns{
      {"run", [](const StrokeRow& s) { return s.run->name; }},
      {"setting", [](const StrokeRow& s) { return s.run->setting; }},
      {"member", [](const StrokeRow& s) { return std::to_string(s.run->member); }},
      // k of [k T/2, (k+1) T/2] (even: forward); a file without the index: the position in the list.
      {"stroke",
       [&](const StrokeRow& s) {
         const std::string k = at(s, "stroke_index");
         return k.empty() ? std::to_string(s.k) : k;
       }},
      {"t1", [&](const StrokeRow& s) { return at(s, "stroke_t1"); }},
      {"t2", [&](const StrokeRow& s) { return at(s, "stroke_t2"); }},
      {"P_B_cm_s", [&](const StrokeRow& s) { return at(s, "P_B_per_stroke", 100); }},
      {"Pi_mean_cm_s", [&](const StrokeRow& s) { return at(s, "Pi_mean_per_stroke", 100); }},
      {"bar_stalled", [&](const StrokeRow& s) { return at(s, "bar_stalled_per_stroke"); }},
      {"bar_travel_m", [&](const StrokeRow& s) { return at(s, "bar_travel_per_stroke"); }},
  };
  std::ostringstream csv;
  for (std::size_t i = 0; i < columns.size(); ++i) csv << (i ? "," : "") << columns[i].first;
  csv << "\n";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (!is_finished(status[i].state)) continue;
    const auto results = read_run_results(folder.result_file(i));
    if (!results) continue;
    const auto strokes = results->per_stroke.find("P_B_per_stroke");
    if (strokes == results->per_stroke.end()) continue;
    for (std::size_t k = 0; k < strokes->second.size(); ++k) {
      const StrokeRow row{&plan.runs[i], k, &*results};
      for (std::size_t c = 0; c < columns.size(); ++c) csv << (c ? "," : "") << csv_cell(columns[c].second(row));
      csv << "\n";
    }
  }
  write_whole_file(path, csv.str());
}

void write_whole_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + "." + attempt_id() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw IoError(path, "cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace granmix::study
