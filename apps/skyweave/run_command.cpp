#include "run_command.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "net_bridges.hpp"
#include "registries.hpp"
#include "run_folder.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/io/external_fc_links.hpp"
#include "skyweave/io/gcs_links.hpp"
#include "skyweave/io/pacer.hpp"
#include "stop_signals.hpp"
#include "view_command.hpp"

namespace skyweave::apps {
namespace {


// --set key=value, then --ns3 NAME=VALUE as network.attributes.NAME (an ns-3 attribute default)
std::vector<engine::Override> parse_sets(const std::vector<std::string>& sets, const std::vector<std::string>& ns3) {
  std::vector<engine::Override> out;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw ConfigError("--set " + s + ": expected key=value");
    out.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  for (const auto& s : ns3) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || s.rfind("ns3::", 0) != 0 || s.find("::", 5) > eq)
      throw ConfigError("--ns3 " + s + ": expected NAME=VALUE with an ns-3 attribute name, e.g. ns3::WifiPhy::RxGain=-10");
    out.push_back({"network.attributes." + s.substr(0, eq), s.substr(eq + 1)});
  }
  return out;
}

std::string default_out_dir(const std::string& scenario_name) {
  // the only wall-clock read that names something: the run folder (outputs inside stay deterministic)
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  std::string base = "runs/" + scenario_name + "-" + buf;
  std::string dir = base;
  for (int i = 2; std::filesystem::exists(dir); ++i) dir = base + "-" + std::to_string(i);
  return dir;
}

void print_progress(const engine::Progress& p, double wall_s, bool final_line) {
  const double speed = wall_s > 0 ? p.now.seconds() / wall_s : 0.0;
  std::fprintf(stderr, "\r  t=%8.1f s", p.now.seconds());
  if (p.duration) std::fprintf(stderr, " / %.0f s", p.duration->seconds());
  std::fprintf(stderr, "  %6.1fx real time  airborne %zu/%zu  missions done %zu/%zu  packets %llu\033[K", speed,
               p.airborne, p.vehicles, p.agents_finished, p.agents_total,
               static_cast<unsigned long long>(p.packets_sent));
  if (final_line) std::fputc('\n', stderr);
  std::fflush(stderr);
}

// the scenario's `missions:` first (relative to its folder), then the command line's (relative to the working dir)
std::vector<MissionLibrarySpec> mission_libraries(const engine::ScenarioConfig* sc, const std::vector<std::string>& cli) {
  std::vector<MissionLibrarySpec> out;
  if (sc)
    for (const auto& lib : sc->mission_libraries) out.push_back({lib.path, lib.where});
  for (const auto& path : cli) out.push_back({path, "--missions"});
  return out;
}

// the built-in registries plus the missions of every plug-in library the scenario and the command line name
Registries registries_for(const engine::ScenarioConfig* sc, const std::vector<std::string>& cli_missions) {
  Registries reg = make_registries();
  load_mission_libraries(reg, mission_libraries(sc, cli_missions));
  return reg;
}

// Paced speeds skyweave honours: below a thousandth of real time the pacer's waits stop being representable.
constexpr double kMinSpeed = 1e-3, kMaxSpeed = 1e6;

// --speed: 0 for "max", else the factor of real time; nullopt for anything else
std::optional<double> parse_speed(const std::string& speed) {
  if (speed == "max") return 0.0;
  char* end = nullptr;
  const double factor = std::strtod(speed.c_str(), &end);
  if (end == speed.c_str() || *end != '\0' || !(factor >= kMinSpeed) || factor > kMaxSpeed) return std::nullopt;
  return factor;
}

std::optional<uint64_t> parse_seed_option(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  try {
    return engine::parse_seed(*text);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("--seed: ") + e.what());
  }
}

// --defaults and --signing-key: the command line wins over the scenario
void apply_command_line(const RunArgs& a, engine::ScenarioConfig& sc) {
  for (const auto& file : a.defaults) {
    const auto params = engine::load_parm_file(file);  // command-line files override the scenario's values
    for (auto& v : sc.vehicles) v.autopilot_params.insert(v.autopilot_params.end(), params.begin(), params.end());
  }
  if (!a.signing_key.empty()) {
    sc.signing_key = engine::parse_signing_key_hex(a.signing_key);
    if (!sc.signing_key) throw ConfigError("--signing-key: expected 64 hex digits (a 32-byte MAVLink signing key)");
  }
  if (!a.signing_links.empty()) (void)io::parse_signing_links(a.signing_links);  // also when no link opens
  if (!a.signing_links.empty() && !sc.signing_key)
    throw ConfigError("--signing-links " + a.signing_links + ": needs a signing key (--signing-key or the scenario's signing_key)");
}

engine::RunOptions run_options(const RunArgs& a, const std::string& scenario_name) {
  engine::RunOptions opts;
  opts.out_dir = a.out_dir.empty() ? default_out_dir(scenario_name) : a.out_dir;
  opts.write_tlogs = !a.no_tlog;
  if (a.threads == "auto") {
    opts.threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  } else {
    char* end = nullptr;
    const long n = std::strtol(a.threads.c_str(), &end, 10);
    if (*end != '\0' || n < 1 || n > 64) throw ConfigError("--threads: expected auto or 1..64, got '" + a.threads + "'");
    opts.threads = static_cast<unsigned>(n);
  }
  return opts;
}

// TCP per MAV (and one shared UDP link) for QGroundControl and friends; says on stderr where they listen
// the vehicles that get ground-station ports: an external flight controller has ports of its own
std::vector<MavId> builtin_vehicle_ids(const engine::ScenarioConfig& sc) {
  std::vector<MavId> ids;
  for (const auto& v : sc.vehicles)
    if (!v.fc.external()) ids.push_back(v.id);
  return ids;
}

io::GcsOptions gcs_options(const RunArgs& a) {
  io::GcsOptions go;
  go.bind_address = a.gcs_bind;
  go.tcp_base_port = a.gcs_tcp_port.value_or(5760);
  if (!a.gcs_udp.empty()) go.udp_target = io::parse_gcs_udp_spec(a.gcs_udp);
  if (!a.signing_links.empty()) go.signing = io::parse_signing_links(a.signing_links);
  return go;
}

// MAVs above 255 repeat lower MAVs' system ids: which one each shows, alone on its own port (core/ids.hpp)
void print_wide_id_mapping(const std::vector<MavId>& ids, const io::GcsLinks& gcs, const io::GcsOptions& go) {
  std::vector<MavId> wide;
  for (const MavId id : ids)
    if (id > kMaxSysidMavId) wide.push_back(id);
  if (!wide.empty() && go.tcp_base_port > 0) {
    std::cerr << "skyweave: ground stations: MAVs above 255 show MAVLink system id 1 + (id - 1) mod 255 on their own "
                 "port (";
    const size_t shown = std::min<size_t>(wide.size(), 3);
    for (size_t i = 0; i < shown; ++i)
      std::cerr << (i ? ", " : "") << "MAV " << wide[i] << " on tcp:" << go.bind_address << ":"
                << gcs.tcp_port_of(wide[i]) << " as system " << int(mavlink_sysid_of(wide[i]));
    if (wide.size() > shown)
      std::cerr << " ... MAV " << wide.back() << " on tcp:" << go.bind_address << ":" << gcs.tcp_port_of(wide.back())
                << " as system " << int(mavlink_sysid_of(wide.back()));
    std::cerr << "); one ground station connected to two MAVs with one system id sees them as one vehicle\n";
  }
  if (!gcs.not_on_udp().empty())
    std::cerr << "skyweave: ground stations: the shared UDP link carries MAVs 1..255 only; " << gcs.not_on_udp().size()
              << " MAVs above 255 (from MAV " << gcs.not_on_udp().front()
              << ") are left off it, since their system ids repeat lower MAVs'\n";
}

std::unique_ptr<io::GcsLinks> attach_ground_stations(engine::Simulation& sim, const RunArgs& a, bool signing) {
  const io::GcsOptions go = gcs_options(a);
  auto gcs = std::make_unique<io::GcsLinks>(sim, go);
  sim.add_live_link(gcs.get());
  const std::vector<MavId> ids = sim.builtin_vehicle_ids();
  if (ids.empty()) return gcs;  // every vehicle's flight controller is external, with ports of its own
  std::cerr << "skyweave: ground stations: ";
  if (go.tcp_base_port > 0) {
    std::cerr << "MAV " << ids.front() << " on tcp:" << go.bind_address << ":" << gcs->tcp_port_of(ids.front());
    if (ids.size() > 1) std::cerr << " ... MAV " << ids.back() << " on tcp:" << go.bind_address << ":" << gcs->tcp_port_of(ids.back());
  } else {
    std::cerr << "no TCP ports";
  }
  if (go.udp_target) std::cerr << (gcs->not_on_udp().empty() ? "; all MAVs" : "; MAVs 1..255") << " on udp:" << *go.udp_target;
  if (signing && (go.signing.tcp || go.signing.udp))
    std::cerr << "; MAVLink 2 signing required on " << (go.signing.tcp && go.signing.udp ? "tcp and udp" : go.signing.tcp ? "tcp" : "udp");
  if (sim.builtin_vehicle_ids().size() < sim.vehicle_ids().size())
    std::cerr << "; none for the vehicles with external flight controllers";
  std::cerr << "\n";
  print_wide_id_mapping(ids, *gcs, go);
  return gcs;
}

// the live view's page paused the run: the simulation's thread waits here (the engine is not told), and a paced run
// then goes on at its pace from where it stopped
void wait_while_paused(const io::LiveView& view, std::optional<io::WallClockPacer>& pacer) {
  const auto since = std::chrono::steady_clock::now();
  while (view.paused() && !stop_signal()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (pacer) pacer->hold(std::chrono::steady_clock::now() - since);
}

// what watching cost (scripts/view-overhead reads this line): CPU time, not wall time, so a busy machine does not
// blur it
void report_view_cost(const io::ViewCost& c) {
  std::fprintf(stderr,
               "skyweave: view cost: %llu snapshots, %.6f s CPU of the simulation thread (%.1f us each); %llu frames "
               "sent, %.6f s CPU of the view thread\n",
               static_cast<unsigned long long>(c.snapshots), c.engine_copy_cpu_s,
               c.snapshots ? c.engine_copy_cpu_s * 1e6 / static_cast<double>(c.snapshots) : 0.0,
               static_cast<unsigned long long>(c.frames_sent), c.view_cpu_s);
}

// steps the run to its end (paced when factor > 0), with the progress line on a terminal; returns the wall time
double fly(engine::Simulation& sim, double factor, bool tty, const io::LiveView* view) {
  io::Stopwatch wall;
  std::optional<io::WallClockPacer> pacer;
  if (factor > 0) pacer.emplace(factor);
  double next_progress_s = 0.5;
  while (sim.step()) {
    if (const int sig = stop_signal()) sim.request_stop(signal_name(sig));
    if (view && view->paused()) wait_while_paused(*view, pacer);
    if (pacer) pacer->wait_until(sim.now());
    if (tty && wall.elapsed_s() >= next_progress_s) {
      print_progress(sim.progress(), wall.elapsed_s(), false);
      next_progress_s = wall.elapsed_s() + 0.25;
    }
  }
  const double wall_s = wall.elapsed_s();
  if (tty) print_progress(sim.progress(), wall_s, true);
  return wall_s;
}

void print_summary(const engine::Progress& p, const std::string& name, double wall_s, const engine::RunOptions& opts) {
  std::printf("skyweave: %s finished at t=%.1f s in %.2f s wall (%.1fx real time)%s\n", name.c_str(), p.now.seconds(),
              wall_s, wall_s > 0 ? p.now.seconds() / wall_s : 0.0, stop_signal() ? " [interrupted]" : "");
  std::printf("  missions finished %zu/%zu, packets sent %llu, delivered records %llu\n", p.agents_finished, p.agents_total,
              static_cast<unsigned long long>(p.packets_sent), static_cast<unsigned long long>(p.packets_delivered));
  std::printf("  results: %s/ (events.csv telemetry.csv packets.csv summary.json%s)\n", opts.out_dir.c_str(),
              opts.write_tlogs ? " mav-<id>.tlog" : "");
}

// the run completed, but these MAVs' missions failed (summary.json `failed_mavs`); each is named once
bool report_failed_missions(const engine::Simulation& sim) {
  const std::vector<MavId> failed = sim.failed_missions();
  for (const MavId id : failed) std::fprintf(stderr, "skyweave: MAV %u: mission failed (see events.csv)\n", static_cast<unsigned>(id));
  return !failed.empty();
}

}  // namespace

void add_missions_option(CLI::App& cmd, std::vector<std::string>& missions) {
  cmd.add_option("--missions", missions,
                 "Mission plug-in library to load (lib*.so built with skyweave_add_mission_library); repeatable")
      ->allow_extra_args(false);  // one file per --missions, so a scenario after it stays the scenario
}

void add_run_options(CLI::App& cmd, RunArgs& a) {
  cmd.add_option("scenario", a.scenario, "Scenario YAML file (e.g. scenarios/three-mav.yaml)")->required();
  cmd.add_option("--out", a.out_dir, "Run folder (default runs/<scenario>-<UTC timestamp>)");
  cmd.add_option("--speed", a.speed,
                 "max (as fast as possible; the default) or a factor of real time, e.g. 1 (implied, and the only "
                 "choice, with an external flight controller)");
  cmd.add_option("--seed", a.seed, "Override the scenario's seed (0 .. 2^64-1)");
  cmd.add_option("--set", a.sets, "Override a scenario field: key=value (e.g. network.range_m=80); repeatable");
  cmd.add_option("--ns3", a.ns3,
                 "Set an ns-3 attribute default for model ns3: NAME=VALUE (e.g. ns3::WifiPhy::RxGain=-10); repeatable");
  cmd.add_flag("--quiet", a.quiet, "No progress line");
  cmd.add_flag("--no-tlog", a.no_tlog, "Do not write mav-<id>.tlog files");
  cmd.add_option("--threads", a.threads, "Threads for stepping flight controllers: auto or N (results are identical)")
      ->default_val("1");
  cmd.add_option("--gcs", a.gcs_udp, "Also share one UDP link with a ground station: udp:HOST:PORT (QGroundControl: udp:127.0.0.1:14550)");
  cmd.add_option("--gcs-tcp-port", a.gcs_tcp_port, "TCP base port: MAV i listens on BASE + 10*(i-1) (default 5760, as ArduPilot SITL)");
  cmd.add_option("--gcs-bind", a.gcs_bind, "Address the ground-station TCP ports bind to (default 127.0.0.1)");
  cmd.add_flag("--no-gcs", a.no_gcs, "No ground-station links even when paced");
  cmd.add_option("--signing-key", a.signing_key,
                 "MAVLink 2 signing key, 64 hex digits (overrides the scenario's signing_key): ground-station links "
                 "then accept only frames signed with it");
  cmd.add_option("--signing-links", a.signing_links,
                 "Which ground-station links require signing with the key: tcp,udp (default), tcp, udp or none");
  cmd.add_option("--defaults", a.defaults, "ArduPilot .parm file (NAME VALUE or NAME,VALUE) applied to every vehicle; repeatable");
  cmd.add_option("--view", a.view,
                 "Serve the live web view on 127.0.0.1:PORT (no PORT: a free one; the address is printed)")
      ->expected(0, 1);
  add_missions_option(cmd, a.missions);
}

namespace {

// with --speed max the ground stations' heartbeats and commands would arrive seconds of simulated time apart
void refuse_unpaced_gcs(const RunArgs& a, double factor) {
  const bool gcs_asked = !a.gcs_udp.empty() || a.gcs_tcp_port.has_value();
  if (!gcs_asked || factor != 0.0) return;
  throw ConfigError(
      "ground-station links (--gcs, --gcs-tcp-port) need a paced run: add --speed 1 (real time) or\n"
      "another finite factor such as --speed 2. With --speed max simulated time runs far ahead of any person\n"
      "or ground station, whose heartbeats and commands would arrive seconds of simulated time apart.");
}

std::string speed_text(double factor) {
  if (factor == 0.0) return "max";
  std::ostringstream os;
  os << factor;
  return os.str();
}

// A run that passed every check `run` makes before it creates its run folder.
struct CheckedRun {
  engine::ScenarioConfig sc;
  Registries reg;  // before the Simulation: it outlives the missions
  double factor = 0.0;  // 0 = max
  engine::RunOptions opts;
  bool with_gcs = false;
};

// bad input must not leave a half-made run folder: everything that can be refused is refused here
CheckedRun checked_run(const RunArgs& a) {
  const std::optional<double> parsed = parse_speed(a.speed.value_or("max"));  // 0 = max
  if (!parsed) {
    std::ostringstream os;
    os << "--speed: expected 'max' or a factor of real time in [" << kMinSpeed << ", " << kMaxSpeed << "], got '"
       << *a.speed << "'";
    throw ConfigError(os.str());
  }
  // before the scenario is known (an external flight controller implies --speed 1, checked again below)
  if (a.speed) refuse_unpaced_gcs(a, *parsed);
  CheckedRun r{engine::load_scenario(a.scenario, parse_sets(a.sets, a.ns3), parse_seed_option(a.seed)), {}, 0.0, {}, false};
  io::check_external_fc_endpoints(r.sc);
  r.factor = io::run_speed(r.sc, a.speed ? parsed : std::nullopt);
  refuse_unpaced_gcs(a, r.factor);
  if (const auto why = bridge_pacing_error(r.sc, r.factor)) throw ConfigError(*why);
  r.reg = registries_for(&r.sc, a.missions);
  apply_command_line(a, r.sc);
  r.opts = run_options(a, r.sc.name);
  engine::check_scenario(r.sc, r.reg.missions, r.reg.networks);
  r.with_gcs = r.factor > 0.0 && !a.no_gcs;
  if (r.with_gcs) io::check_gcs_options(gcs_options(a), builtin_vehicle_ids(r.sc));
  io::check_network_sockets(r.sc);  // bridges and NCU ports: a port in use is refused before the run folder exists
  return r;
}

}  // namespace

void check_run(const RunArgs& a) { (void)checked_run(a); }

int run_scenario(const RunArgs& a) {
  try {
    CheckedRun r = checked_run(a);
    const engine::ScenarioConfig& sc = r.sc;
    const engine::RunOptions& opts = r.opts;
    // the view listens before the run folder exists: a busy port is refused with nothing left behind
    const std::unique_ptr<io::LiveView> view = a.view ? open_live_view(sc, *a.view, r.factor > 0) : nullptr;
    // Until here a signal ends the process at once (nothing exists yet; the checks may plan coverage paths for
    // seconds); from the run folder on, it stops the run at its next step with every output whole.
    catch_stop_signals();
    const RunFolder folder(opts.out_dir, "--out");  // last: every check above leaves nothing behind
    if (folder.replaced() > 0)
      std::cerr << "skyweave: " << opts.out_dir << ": replacing " << folder.replaced() << " files of an earlier run\n";
    engine::Simulation sim(sc, r.reg.missions, r.reg.networks, opts);
    std::cerr << "skyweave: running " << sc.name << " (" << sc.vehicles.size() << " MAVs, network " << sim.network_name()
              << ", seed " << sc.seed << ", speed " << speed_text(r.factor) << ")\n";
    std::unique_ptr<io::GcsLinks> gcs;
    if (r.with_gcs) gcs = attach_ground_stations(sim, a, sc.signing_key.has_value());
    io::ExternalFcLinks external_fcs(sim);  // --no-gcs does not cut a vehicle off its flight controller
    sim.add_live_link(&external_fcs);
    const auto bridges = open_bridges(sim);
    const auto ncu_ports = open_ncu_ports(sim);
    if (view) sim.set_observer(view.get());
    const double wall_s = fly(sim, r.factor, isatty(STDERR_FILENO) && !a.quiet, view.get());
    if (view) {
      sim.publish_snapshot_now();  // the run's last state, which the view's wall-clock rate may have missed
      view->finish();
      report_view_cost(view->cost());
    }
    sim.finish(wall_s);
    report_bridges(bridges);
    report_ncu_ports(ncu_ports);
    print_summary(sim.progress(), sc.name, wall_s, opts);
    if (stop_signal()) return exit_status_for_signal(stop_signal());
    return report_failed_missions(sim) ? kExitMissionFailed : 0;
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

int validate_scenario(const std::string& path, const std::vector<std::string>& missions) {
  try {
    const engine::ScenarioConfig sc = engine::load_scenario(path);
    const Registries reg = registries_for(&sc, missions);
    engine::check_scenario(sc, reg.missions, reg.networks);
    io::check_external_fc_endpoints(sc);
    std::printf("%s: ok (%zu vehicles, network %s)\n", path.c_str(), sc.vehicles.size(), sc.network_model.c_str());
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace skyweave::apps
