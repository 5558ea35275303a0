#include "skyweave/planning/area_file.hpp"

#include <yaml-cpp/yaml.h>

#include <set>

#include "skyweave/core/settings.hpp"
#include "skyweave/core/text_file.hpp"
#include "skyweave/planning/polygon_area.hpp"

namespace skyweave::planning {
namespace {


struct Reader {
  std::string path;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& what) const {
    throw ConfigError(path + ":" + std::to_string(n.Mark().line + 1) + ": field '" + field + "': " + what);
  }
  void only(const YAML::Node& n, const std::string& field, const std::set<std::string>& keys) const {
    if (!n.IsMap()) fail(n, field, "expected a mapping");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!keys.count(k)) {
        std::string list;
        for (const auto& s : keys) list += (list.empty() ? "" : ", ") + s;
        fail(kv.first, field.empty() ? k : field + "." + k, "unknown field; expected one of: " + list);
      }
    }
  }
  template <typename T>
  T get(const YAML::Node& n, const std::string& field) const {
    if (!n || !n.IsScalar()) fail(n, field, "expected a number");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, field, "'" + n.Scalar() + "' is not a valid number");
    }
  }
  YAML::Node seq(const YAML::Node& n, const std::string& field, size_t min_size) const {
    if (!n || !n.IsSequence() || n.size() < min_size)
      fail(n, field, "expected a list of at least " + std::to_string(min_size));
    return n;
  }
  LatLonDeg latlon(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, field, "expected [lat_deg, lon_deg]");
    const LatLonDeg p{get<double>(n[0], field + ".0"), get<double>(n[1], field + ".1")};
    if (!(p.lat_deg >= -90 && p.lat_deg <= 90 && p.lon_deg >= -180 && p.lon_deg <= 180))
      fail(n, field, "latitude must be in [-90, 90] and longitude in [-180, 180]");
    return p;
  }
  Cell cell(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, field, "expected [row, col]");
    return {get<int>(n[0], field + ".0"), get<int>(n[1], field + ".1")};
  }
};

Grid read_grid(const Reader& r, const YAML::Node& g) {
  r.only(g, "grid", {"rows", "cols", "cell_m", "origin", "obstacles"});
  const int rows = r.get<int>(g["rows"], "grid.rows"), cols = r.get<int>(g["cols"], "grid.cols");
  if (rows < 1 || rows > 2000) r.fail(g["rows"], "grid.rows", "must be 1..2000");
  if (cols < 1 || cols > 2000) r.fail(g["cols"], "grid.cols", "must be 1..2000");
  const double cell_m = g["cell_m"] ? r.get<double>(g["cell_m"], "grid.cell_m") : 10.0;
  if (!(cell_m > 0.0 && cell_m <= 1000.0)) r.fail(g["cell_m"], "grid.cell_m", "must be in (0, 1000]");
  Grid grid(rows, cols, cell_m);
  if (g["origin"]) {
    const LatLonDeg o = r.latlon(g["origin"], "grid.origin");
    grid.origin_lat_deg = o.lat_deg;
    grid.origin_lon_deg = o.lon_deg;
  }
  if (g["obstacles"]) {
    const YAML::Node obs = r.seq(g["obstacles"], "grid.obstacles", 0);
    for (size_t i = 0; i < obs.size(); ++i) {
      const std::string f = "grid.obstacles." + std::to_string(i);
      const Cell c = r.cell(obs[i], f);
      if (!grid.inside(c)) r.fail(obs[i], f, "cell outside the " + std::to_string(rows) + " x " + std::to_string(cols) + " grid");
      grid.block(c);
    }
  }
  return grid;
}

Grid read_polygon(const Reader& r, const YAML::Node& p) {
  r.only(p, "polygon", {"cell_m", "vertices", "obstacles"});
  const double cell_m = p["cell_m"] ? r.get<double>(p["cell_m"], "polygon.cell_m") : 10.0;
  std::vector<LatLonDeg> area;
  const YAML::Node v = r.seq(p["vertices"], "polygon.vertices", 3);
  for (size_t i = 0; i < v.size(); ++i) area.push_back(r.latlon(v[i], "polygon.vertices." + std::to_string(i)));
  std::vector<std::vector<LatLonDeg>> obstacles;
  if (p["obstacles"]) {
    const YAML::Node obs = r.seq(p["obstacles"], "polygon.obstacles", 0);
    for (size_t i = 0; i < obs.size(); ++i) {
      const std::string f = "polygon.obstacles." + std::to_string(i);
      const YAML::Node o = r.seq(obs[i], f, 3);
      obstacles.emplace_back();
      for (size_t k = 0; k < o.size(); ++k) obstacles.back().push_back(r.latlon(o[k], f + "." + std::to_string(k)));
    }
  }
  return grid_from_polygon(area, obstacles, cell_m, r.path.c_str());
}

}  // namespace

AreaFile read_area_file(const std::string& path) {
  const std::string text = read_text_file(path, "area file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Reader r{path};
  r.only(root, "", {"grid", "polygon", "start"});
  if (root["grid"].IsDefined() == root["polygon"].IsDefined())
    throw ConfigError(path + ":1: field 'grid': give exactly one of 'grid' and 'polygon'");
  AreaFile out{root["grid"] ? read_grid(r, root["grid"]) : read_polygon(r, root["polygon"]), std::nullopt};
  if (root["start"]) out.start = r.cell(root["start"], "start");
  return out;
}

}  // namespace skyweave::planning
