#include "bench_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "bench_run.hpp"
#include "skyweave/version.hpp"

namespace skyweave::apps {
namespace {

namespace fs = std::filesystem;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// the per-repetition figures of one case
struct CaseRuns {
  BenchCase c;
  std::vector<BenchResult> runs;
  std::optional<BenchResult> counted;  // the cachegrind run, when instructions were counted

  template <class F>
  std::vector<double> each(F f) const {
    std::vector<double> out;
    for (const auto& r : runs) out.push_back(f(r));
    return out;
  }
};

double x_real_time(const BenchResult& r) { return r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0; }

std::string exe_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string machine_text() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " CPUs";
}

std::string utc_now_text() {
  const std::time_t now = std::time(nullptr);  // the report's date only
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void print_table(const std::vector<CaseRuns>& cases, const BenchArgs& a) {
  std::printf("| MAVs | threads | runs | simulated s | wall s, median (min–max) | × real time | vehicle-s per wall s | "
              "peak RSS per MAV | packets delivered per wall s | instructions per vehicle-s |\n");
  std::printf("|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|\n");
  for (const auto& k : cases) {
    const auto wall = k.each([](const BenchResult& r) { return r.wall_s; });
    const double xrt = median(k.each(x_real_time));
    const double rss_kib = median(k.each([](const BenchResult& r) { return static_cast<double>(r.peak_rss_kib); }));
    const double pkts = median(k.each([](const BenchResult& r) { return r.packets_delivered / r.wall_s; }));
    std::string instr = "—";
    if (k.counted) instr = fmt("%.3f M", static_cast<double>(k.counted->instructions) / (k.c.mavs * k.counted->sim_s) / 1e6);
    std::printf("| %d | %u | %zu | %.1f | %.3f (%.3f–%.3f) | %.2f | %.0f | %.0f KiB | %.0f | %s |\n", k.c.mavs,
                k.c.threads, k.runs.size(), median(k.each([](const BenchResult& r) { return r.sim_s; })), median(wall),
                *std::min_element(wall.begin(), wall.end()), *std::max_element(wall.begin(), wall.end()), xrt,
                xrt * k.c.mavs, rss_kib / k.c.mavs, pkts, instr.c_str());
  }
  std::printf("\n%s, `skyweave bench` (skyweave %s), %s; %s. Wall time is the whole `skyweave run` process; peak RSS "
              "is its resident set divided by the MAVs.",
              fs::path(a.scenario).filename().c_str(), kVersion, machine_text().c_str(), utc_now_text().c_str());
  if (a.instructions)
    std::printf(" Instructions: valgrind cachegrind, one run with the first row's threads over the first %g simulated s.",
                a.instructions_duration_s);
  std::printf("\n");
}

void write_csv_row(std::FILE* f, const BenchCase& c, const std::string& repetition, const BenchResult& r) {
  std::fprintf(f, "%d,%u,%s,%.3f,%.3f,%.3f,%.3f,%.1f,%ld,%llu,%llu\n", c.mavs, c.threads, repetition.c_str(), r.sim_s,
               r.wall_s, r.cpu_s, x_real_time(r), x_real_time(r) * c.mavs, r.peak_rss_kib,
               static_cast<unsigned long long>(r.packets_delivered), static_cast<unsigned long long>(r.instructions));
  std::fflush(f);
}

std::vector<int> sizes(const BenchArgs& a) {
  std::vector<int> out = a.mavs;
  if (a.large && std::find(out.begin(), out.end(), 5000) == out.end()) out.push_back(5000);
  return out;
}

// runs every case `repeat` times (and counts instructions once per size), with progress on stderr
std::vector<CaseRuns> run_cases(const BenchArgs& a, const std::string& out_dir, std::FILE* csv) {
  const std::string exe = exe_path();
  std::vector<CaseRuns> cases;
  for (int n : sizes(a)) {
    for (size_t ti = 0; ti < a.threads.size(); ++ti) {
      CaseRuns k;
      k.c = BenchCase{a.scenario, n, a.threads[ti], a.duration_s};
      for (int rep = 1; rep <= a.repeat; ++rep) {
        const std::string dir = out_dir + "/mavs" + std::to_string(n) + "-threads" + std::to_string(k.c.threads) +
                                "-run" + std::to_string(rep);
        std::fprintf(stderr, "skyweave bench: %d MAVs, %u threads, run %d/%d ...", n, k.c.threads, rep, a.repeat);
        k.runs.push_back(run_bench_case(exe, k.c, dir, false));
        std::fprintf(stderr, " %.2f s wall, %.2fx real time\n", k.runs.back().wall_s, x_real_time(k.runs.back()));
        write_csv_row(csv, k.c, std::to_string(rep), k.runs.back());
        if (!a.keep) fs::remove_all(dir);
      }
      if (a.instructions && ti == 0) {
        BenchCase counted = k.c;
        counted.duration_s = a.duration_s > 0 ? std::min(a.duration_s, a.instructions_duration_s) : a.instructions_duration_s;
        const std::string dir = out_dir + "/mavs" + std::to_string(n) + "-instructions";
        std::fprintf(stderr, "skyweave bench: %d MAVs under cachegrind for %g simulated s ...", n, counted.duration_s);
        k.counted = run_bench_case(exe, counted, dir, true);
        std::fprintf(stderr, " %.1f s wall\n", k.counted->wall_s);
        write_csv_row(csv, counted, "instructions", *k.counted);
        if (!a.keep) fs::remove_all(dir);
      }
      cases.push_back(std::move(k));
    }
  }
  return cases;
}

void check_args(const BenchArgs& a) {
  if (!fs::is_regular_file(a.scenario))
    throw std::invalid_argument("--scenario: " + a.scenario +
                                ": no such file (run from the source tree, or give the benchmark scenario's path)");
  for (int n : a.mavs)
    if (n < 1 || n > 65000) throw std::invalid_argument("--mavs: each size must be 1..65000, got " + std::to_string(n));
  for (unsigned t : a.threads)
    if (t < 1 || t > 64) throw std::invalid_argument("--threads: each count must be 1..64, got " + std::to_string(t));
  if (a.instructions && !valgrind_available())
    throw std::invalid_argument("--instructions: valgrind is not installed (Debian package valgrind)");
}

}  // namespace

void add_bench_options(CLI::App& cmd, BenchArgs& a) {
  cmd.add_option("--scenario", a.scenario, "Benchmark scenario; its first vehicles entry is the swarm")
      ->capture_default_str();
  cmd.add_option("--mavs", a.mavs, "Swarm sizes, comma-separated")->delimiter(',')->capture_default_str();
  cmd.add_flag("--large", a.large, "Also 5000 MAVs");
  cmd.add_option("--threads", a.threads, "Thread counts (skyweave run --threads), comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd.add_option("--repeat", a.repeat, "Runs of each case (median and min–max are reported)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd.add_option("--duration", a.duration_s, "Shorten every run to this many simulated seconds (0: the scenario's)")
      ->check(CLI::Range(0.0, 1e6));
  cmd.add_flag("--instructions", a.instructions,
               "Count instructions per vehicle-second with valgrind --tool=cachegrind (one extra run per size)");
  cmd.add_option("--instructions-duration", a.instructions_duration_s,
                 "Simulated seconds of the cachegrind runs")
      ->check(CLI::Range(0.1, 1e6))
      ->capture_default_str();
  cmd.add_option("--out", a.out_dir, "Folder for bench.csv, the run logs and (with --keep) the run folders "
                                     "(default: a temporary folder, removed)");
  cmd.add_flag("--keep", a.keep, "Keep every run folder");
}

int run_bench(const BenchArgs& a) {
  try {
    check_args(a);
  } catch (const std::invalid_argument& e) {
    std::cerr << "skyweave bench: " << e.what() << "\n";
    return 2;
  }
  const bool temporary = a.out_dir.empty();
  std::string out_dir = a.out_dir;
  if (temporary) {
    std::string tmpl = (fs::temp_directory_path() / "skyweave-bench-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) {
      std::cerr << "skyweave bench: cannot create a temporary folder\n";
      return 1;
    }
    out_dir = tmpl;
  }
  try {
    fs::create_directories(out_dir);
    std::FILE* csv = std::fopen((out_dir + "/bench.csv").c_str(), "w");
    if (!csv) throw std::runtime_error(out_dir + "/bench.csv: cannot write");
    std::fprintf(csv, "mavs,threads,repetition,sim_s,wall_s,cpu_s,x_real_time,vehicle_s_per_wall_s,peak_rss_kib,"
                      "packets_delivered,instructions\n");
    const auto cases = run_cases(a, out_dir, csv);
    std::fclose(csv);
    print_table(cases, a);
  } catch (const std::exception& e) {
    std::cerr << "\nskyweave bench: " << e.what() << "\n";
    if (temporary) std::cerr << "skyweave bench: logs kept in " << out_dir << "\n";
    return 1;
  }
  if (temporary) fs::remove_all(out_dir);
  return 0;
}

}  // namespace skyweave::apps
