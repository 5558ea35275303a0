#include "plan_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "skyweave/core/settings.hpp"
#include "skyweave/mission/mission_files.hpp"
#include "skyweave/planning/area_file.hpp"
#include "skyweave/planning/mission_export.hpp"
#include "skyweave/planning/planner.hpp"

namespace skyweave::apps {
namespace {

struct PlanArgs {
  std::string area;
  int rows = 0, cols = 0;
  double cell_m = 10.0;
  std::vector<double> origin{43.000755, -78.776023};  // the UB-ANC Emulator's default home
  std::vector<std::string> obstacles;
  std::string algorithm = "lkhd";
  std::string start;
  bool return_to_start = true;
  int drones = 1;
  uint64_t seed = 1;
  int restarts = planning::LkhdOptions{}.restarts;
  int dls_depth = planning::DlsOptions{}.depth;
  double altitude_m = 5.0;
  double energy_a = planning::EnergyModel{}.a_j_per_m, energy_b = planning::EnergyModel{}.b_j_per_deg;
  std::string out;
};

planning::Cell parse_cell(const std::string& text, const std::string& option) {
  int row = 0, col = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d,%d%c", &row, &col, &extra) != 2)
    throw ConfigError(option + ": '" + text + "' is not ROW,COL");
  return {row, col};
}

planning::Grid make_grid(const PlanArgs& a, std::optional<planning::Cell>& start) {
  if (!a.area.empty()) {
    if (a.rows || a.cols || !a.obstacles.empty())
      throw ConfigError("--area: give the area either as a file or with --rows/--cols/--obstacle, not both");
    planning::AreaFile f = planning::read_area_file(a.area);
    if (!start) start = f.start;
    return std::move(f.grid);
  }
  if (a.rows < 1 || a.rows > 2000) throw ConfigError("--rows: must be 1..2000 (or give --area FILE)");
  if (a.cols < 1 || a.cols > 2000) throw ConfigError("--cols: must be 1..2000");
  if (!(a.cell_m > 0.0 && a.cell_m <= 1000.0)) throw ConfigError("--cell-m: must be in (0, 1000]");
  if (a.origin.size() != 2 || !(a.origin[0] >= -90 && a.origin[0] <= 90 && a.origin[1] >= -180 && a.origin[1] <= 180))
    throw ConfigError("--origin: expected LAT,LON in degrees");
  planning::Grid grid(a.rows, a.cols, a.cell_m);
  grid.origin_lat_deg = a.origin[0];
  grid.origin_lon_deg = a.origin[1];
  for (const auto& o : a.obstacles) {
    const planning::Cell c = parse_cell(o, "--obstacle");
    if (!grid.inside(c)) throw ConfigError("--obstacle: " + o + " is outside the grid");
    grid.block(c);
  }
  return grid;
}

nlohmann::json metrics_json(const planning::PathMetrics& m) {
  return {{"length_m", m.length_m},       {"turning_deg", m.turning_deg}, {"turns", m.turns},
          {"energy_j", m.energy_j},       {"cells_covered", m.cells_covered}, {"free_cells", m.free_cells},
          {"waypoints", m.waypoints}};
}

int run_plan(const PlanArgs& a) {
  std::optional<planning::Cell> start;
  if (!a.start.empty()) start = parse_cell(a.start, "--start");
  const planning::Grid grid = make_grid(a, start);
  if (!start) start = planning::Cell{0, 0};
  if (!grid.inside(*start)) throw ConfigError("--start: " + a.start + " is outside the grid");
  planning::PlanOptions o;
  o.algorithm = planning::parse_algorithm(a.algorithm, "--algorithm");
  o.return_to_start = a.return_to_start;
  o.seed = a.seed;
  if (a.restarts < 1 || a.restarts > 10000) throw ConfigError("--restarts: must be 1..10000");
  o.lkhd.restarts = a.restarts;
  if (a.dls_depth < 1 || a.dls_depth > 8) throw ConfigError("--dls-depth: must be 1..8");
  o.dls.depth = a.dls_depth;
  if (!(a.energy_a > 0.0) || !(a.energy_b >= 0.0)) throw ConfigError("--energy-a / --energy-b: a must be > 0, b >= 0");
  o.model = {a.energy_a, a.energy_b};
  if (!(a.altitude_m > 0.0 && a.altitude_m <= 1000.0)) throw ConfigError("--altitude-m: must be in (0, 1000]");
  if (a.drones < 1 || (a.drones > 1 && a.drones >= grid.free_count()))
    throw ConfigError("--drones: must be 1.." + std::to_string(std::max(1, grid.free_count() - 1)) +
                      " (fewer than the free cells)");
  if (a.out.empty()) throw ConfigError("--out: an output folder is required");
  if (!grid.is_free(grid.index(*start)))
    throw ConfigError("--start: " + grid.describe(grid.index(*start)) + " is an obstacle");

  const std::vector<planning::Plan> plans = planning::plan_drones(grid, grid.index(*start), a.drones, o);

  // everything is planned before the folder is written
  std::filesystem::create_directories(a.out);
  nlohmann::json j = {{"algorithm", a.algorithm}, {"rows", grid.rows()}, {"cols", grid.cols()},
                      {"cell_m", grid.cell_m()}, {"free_cells", grid.free_count()},
                      {"start", {start->row, start->col}}, {"return", a.return_to_start}, {"seed", a.seed},
                      {"energy_model", {{"a_per_m", o.model.a_j_per_m}, {"b_per_deg", o.model.b_j_per_deg},
                                        {"units", "paper units (IJMAV 2019)"}}}};
  std::ofstream csv(a.out + "/metrics.csv");
  csv << "drone,algorithm,length_m,turning_deg,turns,energy_j,cells_covered,free_cells,waypoints\n";
  std::printf("%-6s %-14s %10s %11s %6s %10s %9s\n", "drone", "algorithm", "length_m", "turning_deg", "turns",
              "energy_j", "coverage");
  for (size_t d = 0; d < plans.size(); ++d) {
    const auto& m = plans[d].metrics;
    const std::string base = a.out + "/drone-" + std::to_string(d + 1);
    const mission::MissionPlan mission = planning::walk_to_mission(grid, plans[d].walk, a.altitude_m, 0.0);
    mission::write_mission_file(mission, base + ".waypoints");
    mission::write_mission_file(mission, base + ".plan");
    nlohmann::json dj = metrics_json(m);
    dj["drone"] = d + 1;
    j["drones"].push_back(dj);
    char line[256];
    std::snprintf(line, sizeof line, "%zu,%s,%.3f,%.1f,%d,%.4f,%d,%d,%d\n", d + 1, a.algorithm.c_str(), m.length_m,
                  m.turning_deg, m.turns, m.energy_j, m.cells_covered, m.free_cells, m.waypoints);
    csv << line;
    std::printf("%-6zu %-14s %10.1f %11.0f %6d %10.3f %4d/%-4d\n", d + 1, a.algorithm.c_str(), m.length_m,
                m.turning_deg, m.turns, m.energy_j, m.cells_covered, m.free_cells);
  }
  std::ofstream(a.out + "/metrics.json") << j.dump(2) << "\n";
  std::printf("wrote %s/ (drone-N.waypoints, drone-N.plan, metrics.json, metrics.csv)\n", a.out.c_str());
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  auto* plan = app.add_subcommand("plan", "Plan missions offline");
  plan->require_subcommand(1);
  auto* cov = plan->add_subcommand("coverage", "Minimum-energy coverage path(s) over a grid or lat/lon polygon");
  cov->add_option("--area", a->area, "Area file (YAML/JSON: grid or polygon form; README, Coverage planning)");
  cov->add_option("--rows", a->rows, "Grid rows (instead of --area)");
  cov->add_option("--cols", a->cols, "Grid columns");
  cov->add_option("--cell-m", a->cell_m, "Cell side in metres (default 10)");
  cov->add_option("--origin", a->origin, "North-west corner LAT,LON (default the UB-ANC home)")->delimiter(',')->expected(2);
  cov->add_option("--obstacle", a->obstacles, "Obstacle cell ROW,COL (repeatable)");
  cov->add_option("--algorithm", a->algorithm, "dls | lkhd | boustrophedon (default lkhd)");
  cov->add_option("--start", a->start, "Start cell ROW,COL (default the area file's start, else 0,0)");
  cov->add_flag("--return,!--no-return", a->return_to_start, "Return to the start cell (default on)");
  cov->add_option("--drones", a->drones, "Split the cells among K drones (default 1)");
  cov->add_option("--seed", a->seed, "Seed of LKH-D's restarts (default 1)");
  cov->add_option("--restarts", a->restarts, "LKH-D restarts (default 3)");
  cov->add_option("--dls-depth", a->dls_depth, "DLS look-ahead depth (default 5)");
  cov->add_option("--altitude-m", a->altitude_m, "Flight altitude above home (default 5)");
  cov->add_option("--energy-a", a->energy_a, "Energy per metre, paper units (default 0.1164)");
  cov->add_option("--energy-b", a->energy_b, "Energy per degree turned, paper units (default 0.0173)");
  cov->add_option("--out", a->out, "Output folder")->required();
  cov->final_callback([a] {
    int rc = 0;
    try {
      rc = run_plan(*a);
    } catch (const ConfigError& e) {
      std::cerr << "skyweave: " << e.what() << "\n";
      rc = 2;
    }
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace skyweave::apps
