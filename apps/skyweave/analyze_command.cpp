#include "analyze_command.hpp"

#include <cstdio>
#include <iostream>

#include "skyweave/analysis/experiments.hpp"
#include "skyweave/analysis/flight.hpp"

namespace skyweave::apps {
namespace {

struct AnalyzeArgs {
  std::vector<std::string> runs;
  std::string out = "link.csv";
  std::string run;
  std::string out_dir = ".";
  std::string prefix;
  int src = 1, dst = 7;
  int mav = 1;
  analysis::FlightTargets targets;
  std::string markdown;
  bool check = false;
};

int guarded(const std::function<void()>& fn) {
  try {
    fn();
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

void write_text(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw ConfigError(path + ": cannot create output file");
  std::fputs(text.c_str(), f);
  if (std::fclose(f) != 0) throw ConfigError(path + ": write failed");
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* analyze = app.add_subcommand("analyze", "Tables of the paper's network experiments from run folders");
  analyze->require_subcommand(1);

  auto* link = analyze->add_subcommand("link", "Node-to-node: link.csv (model, rate, stop, distance, mean RSS, sent, received)");
  link->add_option("runs", args->runs, "Run folders of node-to-node runs")->required();
  link->add_option("--out", args->out, "Output CSV (default link.csv)");
  link->add_option("--fidelity", args->markdown,
                   "Also write the RSS thresholds against plain ns-3.37 (docs/fidelity.md's table) to this Markdown file");
  link->final_callback([args] {
    const int rc = guarded([&] {
      std::vector<analysis::LinkStop> all;
      for (const auto& r : args->runs) {
        auto rows = analysis::analyse_link(analysis::load_run(r));
        all.insert(all.end(), rows.begin(), rows.end());
      }
      analysis::write_link_csv(args->out, all);
      if (!args->markdown.empty()) {
        write_text(args->markdown, analysis::link_fidelity_markdown(all));
      }
      std::printf("wrote %s (%zu stops from %zu runs)\n", args->out.c_str(), all.size(), args->runs.size());
    });
    if (rc) throw CLI::RuntimeError(rc);
  });

  auto* flight = analyze->add_subcommand(
      "flight", "Take-off, step, hold and LAND segments of one MAV against ArduCopter SITL (docs/fidelity.md)");
  flight->add_option("run", args->run, "Run folder of a takeoff-loiter-land run")->required();
  flight->add_option("--mav", args->mav, "MAV to measure (default 1)");
  flight->add_option("--altitude", args->targets.altitude_m, "take-off altitude flown, m (default 5)");
  flight->add_option("--east", args->targets.east_m, "east step flown, m (default 5)");
  flight->add_option("--markdown", args->markdown, "Write the table to this file instead of standard output");
  flight->add_flag("--check", args->check, "Exit 1 when a figure is outside its tolerance");
  flight->final_callback([args] {
    bool ok = true;
    const int rc = guarded([&] {
      const auto rows = analysis::compare_with_sitl(
          analysis::measure_flight(args->run, static_cast<MavId>(args->mav), args->targets));
      const std::string table = analysis::fidelity_markdown(rows);
      if (args->markdown.empty()) {
        std::fputs(table.c_str(), stdout);
      } else {
        write_text(args->markdown, table);
      }
      for (const auto& r : rows) {
        if (r.within()) continue;
        ok = false;
        std::fprintf(stderr, "skyweave: %s: %.3f %s is outside its tolerance of %.3f\n", r.segment.c_str(), r.skyweave,
                     r.unit.c_str(), r.sitl);
      }
    });
    if (rc) throw CLI::RuntimeError(rc);
    if (args->check && !ok) throw CLI::RuntimeError(1);
  });

  auto* e2e = analyze->add_subcommand("end-to-end", "End-to-end: throughput, time series, overhead and delay CDF");
  e2e->add_option("run", args->run, "Run folder of an end-to-end run")->required();
  e2e->add_option("--src", args->src, "Source MAV (default 1)");
  e2e->add_option("--dst", args->dst, "Destination MAV (default 7)");
  e2e->add_option("--out-dir", args->out_dir, "Where to write the CSV files (default .)");
  e2e->add_option("--prefix", args->prefix, "File name prefix, e.g. olsr-100-");
  e2e->final_callback([args] {
    const int rc = guarded([&] {
      const auto e = analysis::analyse_end_to_end(analysis::load_run(args->run), static_cast<MavId>(args->src),
                                                  static_cast<MavId>(args->dst));
      analysis::write_end_to_end(args->out_dir, args->prefix, e);
      std::printf("%s: sent %llu received %llu (%.1f%%), tx %.1f B/s rx %.1f B/s\n", e.routing.c_str(),
                  static_cast<unsigned long long>(e.sent), static_cast<unsigned long long>(e.received),
                  100.0 * static_cast<double>(e.received) / static_cast<double>(e.sent), e.app_tx_bytes_per_s,
                  e.app_rx_bytes_per_s);
    });
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace skyweave::apps
