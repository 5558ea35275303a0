#include "sweep_table.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "skyweave/core/settings.hpp"

namespace skyweave::apps {
namespace {

using Json = nlohmann::ordered_json;

// summary.json keys that depend on the wall clock (engine::Simulation::write_summary): kept for the last columns
constexpr const char* kWallTimeKey = "wall_time_s";
constexpr const char* kSpeedKey = "speed_x_real_time";

std::string cell_of(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();  // numbers in nlohmann's shortest round-trip form, true/false
}

// a list of objects that each carry a numeric "id" (the MAVs) is keyed by id, not by position
bool keyed_by_id(const Json& list) {
  if (list.empty()) return false;
  for (const auto& e : list)
    if (!e.is_object() || !e.contains("id") || !e.at("id").is_number_integer()) return false;
  return true;
}

bool all_scalars(const Json& list) {
  for (const auto& e : list)
    if (e.is_structured()) return false;
  return true;
}

void flatten(const Json& v, const std::string& key, FlatMetrics& out) {
  const auto child = [&](const std::string& name) { return key.empty() ? name : key + "." + name; };
  if (v.is_object()) {
    for (const auto& [name, member] : v.items()) flatten(member, child(name), out);
  } else if (v.is_array() && keyed_by_id(v)) {
    for (const auto& e : v) flatten(e, child(e.at("id").dump()), out);
  } else if (v.is_array() && all_scalars(v)) {
    std::string joined;
    for (const auto& e : v) {
      if (!joined.empty()) joined += ' ';
      joined += cell_of(e);
    }
    out.emplace_back(key, joined);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) flatten(v[i], child(std::to_string(i)), out);
  } else {
    out.emplace_back(key, cell_of(v));
  }
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void append_row(std::string& csv, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) csv += ',';
    csv += csv_cell(cells[i]);
  }
  csv += "\n";
}

}  // namespace

SweepRunResult flatten_summary(const std::string& json_text, const std::string& path) {
  Json j;
  try {
    j = Json::parse(json_text);
  } catch (const Json::exception& e) {
    throw ConfigError(path + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw ConfigError(path + ": not a run summary (not a JSON object)");
  SweepRunResult r;
  if (j.contains(kWallTimeKey)) r.wall_time_s = cell_of(j[kWallTimeKey]);
  if (j.contains(kSpeedKey)) r.speed_x_real_time = cell_of(j[kSpeedKey]);
  r.all_missions_finished = j.value("all_missions_finished", false);
  j.erase(kWallTimeKey);
  j.erase(kSpeedKey);
  r.metrics.emplace();
  flatten(j, "", *r.metrics);
  return r;
}

SweepRunResult read_run_result(const std::string& dir, const SweepRun& run) {
  const std::string path = sweep_run_dir(dir, run) + "/summary.json";
  SweepRunResult r;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path + ": cannot read");
    std::ostringstream text;
    text << in.rdbuf();
    r = flatten_summary(text.str(), path);
  }
  r.record = read_run_record(dir, run);
  return r;
}

std::string run_outcome(const SweepRunResult& result) {
  if (!result.record) return "not_run";
  const SweepRunRecord& rec = *result.record;
  if (!rec.signal.empty() || rec.exit_status > 128) return "interrupted";
  if (rec.exit_status == 2) return "bad_input";
  if (rec.exit_status != 0 || !result.metrics) return "failed";
  return result.all_missions_finished ? "finished" : "unfinished";
}

std::string sweep_csv(const SweepPlan& plan, const std::vector<SweepRunResult>& results) {
  std::vector<std::string> header{"run"};
  for (const auto& axis : plan.axes) header.push_back(axis.key);
  for (const char* fixed : {"seed", "outcome", "exit_status"}) header.emplace_back(fixed);
  std::set<std::string> taken(header.begin(), header.end());
  for (const char* wall : {"wall_s", kWallTimeKey, kSpeedKey}) taken.insert(wall);

  // metric columns: first appearance over the runs in plan order, so any process that merges gets the same order
  std::vector<std::string> metric_keys;
  std::set<std::string> seen;
  for (const auto& r : results)
    if (r.metrics)
      for (const auto& [key, cell] : *r.metrics)
        if (seen.insert(key).second) metric_keys.push_back(key);
  for (const auto& key : metric_keys) header.push_back(taken.count(key) ? "summary." + key : key);
  for (const char* wall : {"wall_s", kWallTimeKey, kSpeedKey}) header.emplace_back(wall);

  std::string csv;
  append_row(csv, header);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const SweepRun& run = plan.runs[i];
    const SweepRunResult& r = results.at(i);
    std::vector<std::string> row{run.name};
    row.insert(row.end(), run.values.begin(), run.values.end());
    row.push_back(std::to_string(run.seed));
    row.push_back(run_outcome(r));
    row.push_back(r.record ? std::to_string(r.record->exit_status) : "");
    std::map<std::string, std::string> cells;
    if (r.metrics) cells.insert(r.metrics->begin(), r.metrics->end());
    for (const auto& key : metric_keys) {
      const auto it = cells.find(key);
      row.push_back(it == cells.end() ? "" : it->second);
    }
    std::ostringstream wall;
    if (r.record) wall << r.record->wall_s;
    row.push_back(wall.str());
    row.push_back(r.wall_time_s);
    row.push_back(r.speed_x_real_time);
    append_row(csv, row);
  }
  return csv;
}

}  // namespace skyweave::apps
