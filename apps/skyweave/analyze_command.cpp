#include "analyze_command.hpp"

#include <cstdio>
#include <iostream>

#include "skyweave/analysis/experiments.hpp"

namespace skyweave::apps {
namespace {

struct AnalyzeArgs {
  std::vector<std::string> runs;
  std::string out = "link.csv";
  std::string run;
  std::string out_dir = ".";
  std::string prefix;
  int src = 1, dst = 7;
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

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto args = std::make_shared<AnalyzeArgs>();
  auto* analyze = app.add_subcommand("analyze", "Tables of the paper's network experiments from run folders");
  analyze->require_subcommand(1);

  auto* link = analyze->add_subcommand("link", "Node-to-node: link.csv (model, rate, stop, distance, mean RSS, sent, received)");
  link->add_option("runs", args->runs, "Run folders of node-to-node runs")->required();
  link->add_option("--out", args->out, "Output CSV (default link.csv)");
  link->final_callback([args] {
    const int rc = guarded([&] {
      std::vector<analysis::LinkStop> all;
      for (const auto& r : args->runs) {
        auto rows = analysis::analyse_link(analysis::load_run(r));
        all.insert(all.end(), rows.begin(), rows.end());
      }
      analysis::write_link_csv(args->out, all);
      std::printf("wrote %s (%zu stops from %zu runs)\n", args->out.c_str(), all.size(), args->runs.size());
    });
    if (rc) throw CLI::RuntimeError(rc);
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
