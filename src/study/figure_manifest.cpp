// figures.toml (see figure_manifest.hpp).
#include "study/figure_manifest.hpp"

#include <scene/toml.hpp>

#include <filesystem>
#include <sstream>

namespace granmix::study {

std::string figure_manifest(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status) {
  namespace fs = std::filesystem;
  auto relative = [&](const std::string& file) { return fs::relative(file, folder.dir()).generic_string(); };
  toml::table runs, settings;
  auto add = [&runs](const std::string& name, const std::vector<std::string>& files) {
    toml::array a;
    for (const auto& f : files) a.push_back(f);
    runs.insert_or_assign(name, std::move(a));
  };
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (!is_finished(status[i].state)) continue;
    const std::string file = relative(folder.result_file(i));
    add(plan.runs[i].name, {file});
    for (const auto& a : plan.runs[i].aliases) add(a, {file});
  }
  for (const Setting& s : plan.settings) {
    std::vector<std::string> files;
    for (const std::size_t i : s.runs)
      if (is_finished(status[i].state)) files.push_back(relative(folder.result_file(i)));
    const std::string row = plan.ensembles ? s.name : plan.runs[s.runs.front()].name;
    for (const std::string& name : [&] {
           std::vector<std::string> n{s.name};
           n.insert(n.end(), s.aliases.begin(), s.aliases.end());
           return n;
         }()) {
      settings.insert_or_assign(name, row);
      if (!files.empty() && (plan.ensembles || !runs.contains(name))) add(name, files);
    }
  }
  toml::table manifest;
  manifest.insert("study", plan.spec.name);
  manifest.insert("summary", "summary.csv");
  manifest.insert("ensembles", plan.ensembles);
  manifest.insert("runs", std::move(runs));
  manifest.insert("settings", std::move(settings));
  toml::array figures;
  for (const FigureSpec& f : plan.spec.figures) {
    toml::table t;
    t.insert("name", f.name);
    t.insert("kind", f.kind);
    if (!f.title.empty()) t.insert("title", f.title);
    toml::array names;
    for (const auto& r : f.runs) names.push_back(r);
    t.insert("runs", std::move(names));
    if (!f.columns.empty()) {
      toml::array c;
      for (const auto& x : f.columns) c.push_back(x);
      t.insert("columns", std::move(c));
    }
    if (!f.column.empty()) t.insert("column", f.column);
    if (!f.x.empty()) t.insert("x", f.x);
    if (!f.row_key.empty()) t.insert("row_key", f.row_key);
    if (!f.column_key.empty()) t.insert("column_key", f.column_key);
    if (!f.times.empty()) {
      toml::array times;
      for (double x : f.times) times.push_back(x);
      t.insert("times", std::move(times));
    }
    figures.push_back(std::move(t));
  }
  manifest.insert("figure", std::move(figures));
  std::ostringstream text;
  text << manifest << "\n";
  return text.str();
}

}  // namespace granmix::study
