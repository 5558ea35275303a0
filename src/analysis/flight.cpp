#include "skyweave/analysis/flight.hpp"

#include "csv_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "skyweave/analysis/run_data.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::analysis {
namespace {

constexpr double kLiftoffAltM = 0.2;  // lift-off and touchdown: relative altitude above / below 0.2 m
constexpr double kHoldSettleS = 5.0;  // the hold error is taken from 5 s into the hold

using Track = std::vector<TrackPoint>;

/// First time at or after `from_s` where `value` crosses `threshold` upwards (rising) or downwards, interpolated
/// linearly between the two samples around the crossing.
template <class Value>
std::optional<double> crossing(const Track& t, double from_s, double threshold, bool rising, Value value) {
  for (size_t i = 1; i < t.size(); ++i) {
    if (t[i].time_s < from_s) continue;
    const double a = value(t[i - 1]), b = value(t[i]);
    const bool crossed = rising ? (a <= threshold && b > threshold) : (a >= threshold && b < threshold);
    if (!crossed) continue;
    if (t[i - 1].time_s < from_s) return t[i].time_s;
    return t[i - 1].time_s + (threshold - a) / (b - a) * (t[i].time_s - t[i - 1].time_s);
  }
  return std::nullopt;
}

double alt(const TrackPoint& p) { return p.rel_alt_m; }

/// Largest value of `value` over samples in [from_s, to_s].
template <class Value>
double peak(const Track& t, double from_s, double to_s, Value value) {
  double best = -INFINITY;
  for (const auto& p : t)
    if (p.time_s >= from_s && p.time_s <= to_s) best = std::max(best, value(p));
  return best;
}

struct Events {
  std::optional<double> arm, land, disarm, step_start, hold_start, hold_end;
};

Events mission_events(const RunData& run, MavId mav) {
  Events e;
  for (const auto& r : run.events) {
    if (r.mav != mav) continue;
    auto first = [&](std::optional<double>& slot) { if (!slot) slot = r.time_s; };
    if (r.event == "ARM") first(e.arm);
    if (r.event == "MODE" && r.detail == "LAND") first(e.land);
    if (r.event == "DISARM") first(e.disarm);
    if (r.event == "reached_altitude") first(e.step_start);
    if (r.event == "loiter_start") first(e.hold_start);
    if (r.event == "loiter_end") first(e.hold_end);
  }
  return e;
}

double need(const std::optional<double>& v, const std::string& dir, const std::string& what) {
  if (!v) throw ConfigError(dir + ": no " + what + " (not a finished take-off, step, hold and LAND flight?)");
  return *v;
}

std::string figure(double v, const std::string& unit) {
  if (std::isnan(v)) return "—";
  char buf[32];
  std::snprintf(buf, sizeof buf, unit == "m" ? "%.3f %s" : "%.2f %s", v, unit.c_str());
  return buf;
}

}  // namespace

std::vector<TrackPoint> load_track(const std::string& run_dir, MavId mav) {
  const std::string path = run_dir + "/telemetry.csv";
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open (is this a skyweave run folder?)");
  std::vector<TrackPoint> out;
  std::optional<LocalFrame> frame;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (lineno == 1 || line.empty()) continue;  // header: time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn,ve,vd,...
    const auto c = split_csv_line(line);
    if (c.size() < 9) throw ConfigError(path + ":" + std::to_string(lineno) + ": expected at least 9 columns");
    try {
      if (detail::integer<MavId>(c[1], "mav") != mav) continue;
      const GeoPoint g{detail::number(c[2], "lat_deg"), detail::number(c[3], "lon_deg"), detail::number(c[4], "alt_m")};
      if (!frame) frame.emplace(GeoPoint{g.lat_deg, g.lon_deg, 0.0});
      const Vec3 ned = frame->to_ned(GeoPoint{g.lat_deg, g.lon_deg, 0.0});
      out.push_back({detail::number(c[0], "time_s"), ned.x(), ned.y(), detail::number(c[5], "rel_alt_m"),
                     -detail::number(c[8], "vd_m_s")});
    } catch (const ConfigError& e) {
      throw ConfigError(path + ":" + std::to_string(lineno) + ": " + e.what());
    }
  }
  if (out.size() < 2) throw ConfigError(path + ": fewer than two samples of MAV " + std::to_string(mav));
  return out;
}

FlightFigures measure_flight(const std::string& run_dir, MavId mav, const FlightTargets& targets) {
  const RunData run = load_run(run_dir);
  const Track t = load_track(run_dir, mav);
  const Events e = mission_events(run, mav);
  const double arm = need(e.arm, run_dir, "ARM event");
  const double land = need(e.land, run_dir, "MODE LAND event");
  const double step = need(e.step_start, run_dir, "reached_altitude event");
  const double hold = need(e.hold_start, run_dir, "loiter_start event");
  const double hold_end = need(e.hold_end, run_dir, "loiter_end event");
  const double disarm = need(e.disarm, run_dir, "DISARM event");
  const double a = targets.altitude_m, east = targets.east_m;
  const double liftoff = need(crossing(t, arm, kLiftoffAltM, true, alt), run_dir, "lift-off above 0.2 m");
  const double at_4_5 = need(crossing(t, liftoff, 4.5, true, alt), run_dir, "climb through 4.5 m");
  const double touchdown = need(crossing(t, land, kLiftoffAltM, false, alt), run_dir, "touchdown below 0.2 m");
  auto east_of = [](const TrackPoint& p) { return p.east_m; };

  FlightFigures f;
  f.arm_to_liftoff_s = liftoff - arm;
  f.liftoff_to_4_5_s = at_4_5 - liftoff;
  f.land_to_touchdown_s = touchdown - land;
  f.touchdown_to_disarm_s = disarm - touchdown;
  f.climb_peak_m_s = peak(t, liftoff, land, [](const TrackPoint& p) { return p.climb_m_s; });
  // LAND's steady rate: 3 m over the time from 4 m down to 1 m (past the transient where the descent starts)
  f.descent_rate_m_s = 3.0 / (need(crossing(t, land, 1.0, false, alt), run_dir, "descent through 1 m") -
                              need(crossing(t, land, 4.0, false, alt), run_dir, "descent through 4 m"));
  f.climb_rise_s = need(crossing(t, arm, 0.9 * a, true, alt), run_dir, "climb through 90 %") -
                   need(crossing(t, arm, 0.1 * a, true, alt), run_dir, "climb through 10 %");
  f.climb_overshoot_m = peak(t, liftoff, land, alt) - a;
  f.east_rise_s = need(crossing(t, step, 0.9 * east, true, east_of), run_dir, "east step through 90 %") -
                  need(crossing(t, step, 0.1 * east, true, east_of), run_dir, "east step through 10 %");
  f.east_overshoot_m = peak(t, step, land, east_of) - east;
  f.hold_error_m = peak(t, hold + kHoldSettleS, hold_end, [&](const TrackPoint& p) {
    return std::sqrt(p.north_m * p.north_m + (p.east_m - east) * (p.east_m - east) + (p.rel_alt_m - a) * (p.rel_alt_m - a));
  });
  f.descent_rise_s = need(crossing(t, land, 0.1 * a, false, alt), run_dir, "descent through 10 %") -
                     need(crossing(t, land, 0.9 * a, false, alt), run_dir, "descent through 90 %");
  return f;
}

double FidelityRow::ratio() const { return std::isnan(sitl) || sitl == 0.0 ? NAN : skyweave / sitl; }

bool FidelityRow::within() const {
  if (std::isnan(sitl)) return true;  // reported only
  if (upper_bound) return skyweave <= sitl;
  if (abs_tolerance > 0.0) return std::fabs(skyweave - sitl) <= abs_tolerance;
  return std::fabs(skyweave / sitl - 1.0) <= rel_tolerance;
}

std::vector<FidelityRow> compare_with_sitl(const FlightFigures& f) {
  // ArduCopter 4.7.0-dev SITL (--model +, default copter.parm), the same mission flown by skyweave's agent: MAV 1 of
  // the three-MAV mission (take off to 5 m, 5 m east, 20 s hold, LAND), measured from SITL's telemetry (docs/fidelity.md)
  const double none = NAN;
  return {
      {"arm ACK → lift-off", "ARM to relative altitude > 0.2 m", f.arm_to_liftoff_s, 4.04, "s", 0.10, 0, false},
      {"lift-off → 4.5 m", "relative altitude 0.2 m to 4.5 m", f.liftoff_to_4_5_s, 3.12, "s", 0.10, 0, false},
      {"LAND ACK → touchdown", "mode LAND to relative altitude < 0.2 m", f.land_to_touchdown_s, 9.99, "s", 0.10, 0, false},
      {"touchdown → disarm", "relative altitude < 0.2 m to DISARM", f.touchdown_to_disarm_s, 2.56, "s", 0.10, 0, false},
      {"climb peak", "largest climb rate from lift-off to LAND", f.climb_peak_m_s, 1.80, "m/s", 0.10, 0, false},
      {"descent rate", "LAND: mean descent rate from 4 m to 1 m", f.descent_rate_m_s, 0.50, "m/s", 0.10, 0, false},
      {"climb step: rise", "10 % → 90 % of the take-off altitude", f.climb_rise_s, none, "s", 0, 0, false},
      {"climb step: overshoot", "highest altitude above the take-off altitude", f.climb_overshoot_m, 0.025, "m", 0, 0.10,
       false},
      {"east step: rise", "10 % → 90 % of the 5 m step east", f.east_rise_s, none, "s", 0, 0, false},
      {"east step: overshoot", "farthest east beyond the step", f.east_overshoot_m, 0.16, "m", 0, 0.15, false},
      {"hold error", "largest 3-D distance from the hold point, from 5 s into the hold", f.hold_error_m, 0.5, "m", 0, 0,
       true},
      {"descent step: rise", "LAND: 90 % → 10 % of the take-off altitude", f.descent_rise_s, none, "s", 0, 0, false},
  };
}

std::string fidelity_markdown(const std::vector<FidelityRow>& rows) {
  std::string out =
      "| segment | definition | skyweave | ArduCopter SITL | ratio | tolerance | within |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    char ratio[32] = "—", tol[48] = "reported only";
    if (!std::isnan(r.ratio())) std::snprintf(ratio, sizeof ratio, "×%.2f", r.ratio());
    if (r.upper_bound) {
      std::snprintf(tol, sizeof tol, "≤ %s", figure(r.sitl, r.unit).c_str());
    } else if (r.abs_tolerance > 0) {
      std::snprintf(tol, sizeof tol, "± %s", figure(r.abs_tolerance, r.unit).c_str());
    } else if (r.rel_tolerance > 0) {
      std::snprintf(tol, sizeof tol, "± %.0f %%", 100.0 * r.rel_tolerance);
    }
    const char* ok = std::isnan(r.sitl) ? "—" : (r.within() ? "yes" : "**no**");
    out += "| " + r.segment + " | " + r.definition + " | " + figure(r.skyweave, r.unit) + " | " +
           (r.upper_bound ? "≤ " : "") + figure(r.sitl, r.unit) + " | " + ratio + " | " + tol + " | " + ok + " |\n";
  }
  return out;
}

}  // namespace skyweave::analysis
