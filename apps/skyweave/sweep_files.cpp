#include "sweep_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "skyweave/core/settings.hpp"

namespace skyweave::apps {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kPlanFormat = 1;  // "skyweave_sweep" in sweep.json; raised when the layout changes

// reads a JSON file; nullopt when it does not exist
std::optional<Json> read_json(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot read: " + std::strerror(errno));
  try {
    return Json::parse(in);
  } catch (const Json::exception& e) {
    throw ConfigError(path + ": not JSON: " + e.what());
  }
}

// the member `name` of `j` with the wanted type, or a ConfigError naming the file and the field
const Json& field(const Json& j, const std::string& name, Json::value_t type, const std::string& path,
                  const std::string& where) {
  const std::string full = where.empty() ? name : where + "." + name;
  if (!j.is_object() || !j.contains(name)) throw ConfigError(path + ": field '" + full + "': missing");
  const Json& v = j.at(name);
  const bool ok = type == Json::value_t::number_unsigned ? v.is_number_unsigned()
                  : type == Json::value_t::number_integer ? v.is_number_integer()
                  : type == Json::value_t::number_float   ? v.is_number()
                                                          : v.type() == type;
  if (!ok) throw ConfigError(path + ": field '" + full + "': has the wrong type (" + v.type_name() + ")");
  return v;
}

std::vector<std::string> strings(const Json& array, const std::string& path, const std::string& where) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < array.size(); ++i) {
    if (!array[i].is_string()) throw ConfigError(path + ": field '" + where + "." + std::to_string(i) + "': not text");
    out.push_back(array[i].get<std::string>());
  }
  return out;
}

}  // namespace

std::string sweep_plan_path(const std::string& dir) { return dir + "/sweep.json"; }
std::string sweep_run_dir(const std::string& dir, const SweepRun& run) { return dir + "/runs/" + run.name; }
std::string sweep_run_log_path(const std::string& dir, const SweepRun& run) { return sweep_run_dir(dir, run) + "/run.log"; }
std::string sweep_record_path(const std::string& dir, const SweepRun& run) {
  return sweep_run_dir(dir, run) + "/sweep-run.json";
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw ConfigError(path + ": cannot write: " + std::strerror(errno));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot write: " + why);
  }
}

void write_sweep_plan(const std::string& dir, const SweepPlan& plan) {
  Json j;
  j["skyweave_sweep"] = kPlanFormat;
  j["scenario"] = plan.scenario;
  j["axes"] = Json::array();
  for (const auto& axis : plan.axes) j["axes"].push_back({{"key", axis.key}, {"values", axis.values}});
  j["seeds"] = plan.seeds;
  j["run_options"] = {{"threads", plan.options.threads}, {"no_tlog", plan.options.no_tlog},
                      {"missions", plan.options.missions}};
  j["runs"] = Json::array();
  for (const auto& run : plan.runs)
    j["runs"].push_back({{"index", run.index}, {"name", run.name}, {"values", run.values}, {"seed", run.seed}});
  write_file_atomically(sweep_plan_path(dir), j.dump(2) + "\n");
}

SweepPlan read_sweep_plan(const std::string& dir) {
  using T = Json::value_t;
  const std::string path = sweep_plan_path(dir);
  const auto j = read_json(path);
  if (!j) throw ConfigError(path + ": no sweep plan here (is " + dir + " a folder made by skyweave sweep?)");
  if (field(*j, "skyweave_sweep", T::number_unsigned, path, "") != kPlanFormat)
    throw ConfigError(path + ": field 'skyweave_sweep': written by another skyweave version (format " +
                      field(*j, "skyweave_sweep", T::number_unsigned, path, "").dump() + ", this one reads " +
                      std::to_string(kPlanFormat) + ")");
  SweepPlan plan;
  plan.scenario = field(*j, "scenario", T::string, path, "").get<std::string>();
  const Json& axes = field(*j, "axes", T::array, path, "");
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const std::string where = "axes." + std::to_string(a);
    plan.axes.push_back({field(axes[a], "key", T::string, path, where).get<std::string>(),
                         strings(field(axes[a], "values", T::array, path, where), path, where + ".values")});
  }
  for (const auto& s : field(*j, "seeds", T::array, path, "")) {
    if (!s.is_number_unsigned()) throw ConfigError(path + ": field 'seeds': not a list of seeds");
    plan.seeds.push_back(s.get<uint64_t>());
  }
  const Json& opts = field(*j, "run_options", T::object, path, "");
  plan.options.threads = field(opts, "threads", T::string, path, "run_options").get<std::string>();
  plan.options.no_tlog = field(opts, "no_tlog", T::boolean, path, "run_options").get<bool>();
  plan.options.missions = strings(field(opts, "missions", T::array, path, "run_options"), path, "run_options.missions");
  const Json& runs = field(*j, "runs", T::array, path, "");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string where = "runs." + std::to_string(i);
    SweepRun run;
    run.index = field(runs[i], "index", T::number_unsigned, path, where).get<std::size_t>();
    run.name = field(runs[i], "name", T::string, path, where).get<std::string>();
    run.values = strings(field(runs[i], "values", T::array, path, where), path, where + ".values");
    run.seed = field(runs[i], "seed", T::number_unsigned, path, where).get<uint64_t>();
    if (run.index != i || run.values.size() != plan.axes.size() || run.name.empty() ||
        run.name.find('/') != std::string::npos || run.name[0] == '.')
      throw ConfigError(path + ": field '" + where + "': does not fit the plan (index, values or name)");
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

void write_run_record(const std::string& dir, const SweepRun& run, const SweepRunRecord& record) {
  Json j;
  j["exit_status"] = record.exit_status;
  j["signal"] = record.signal.empty() ? Json(nullptr) : Json(record.signal);
  j["wall_s"] = record.wall_s;
  write_file_atomically(sweep_record_path(dir, run), j.dump(2) + "\n");
}

std::optional<SweepRunRecord> read_run_record(const std::string& dir, const SweepRun& run) {
  using T = Json::value_t;
  const std::string path = sweep_record_path(dir, run);
  const auto j = read_json(path);
  if (!j) return std::nullopt;
  SweepRunRecord r;
  const Json& status = field(*j, "exit_status", T::number_integer, path, "");
  r.exit_status = status.get<int>();
  const Json& signal = j->contains("signal") ? j->at("signal") : Json();
  if (signal.is_string()) r.signal = signal.get<std::string>();
  r.wall_s = field(*j, "wall_s", T::number_float, path, "").get<double>();
  return r;
}

}  // namespace skyweave::apps
