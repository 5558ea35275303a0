#include "bench_run.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "skyweave/io/pacer.hpp"

extern char** environ;

namespace skyweave::apps {
namespace {

struct ChildExit {
  int status = 0;
  rusage usage{};
};

// posix_spawnp(argv) with stdout and stderr into `log_path`; waits for it and returns its status and resource use
ChildExit spawn_and_wait(const std::vector<std::string>& argv, const std::string& log_path) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  ChildExit out;
  while (wait4(pid, &out.status, 0, &out.usage) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("wait4: ") + std::strerror(errno));
  }
  return out;
}

double seconds(const timeval& tv) { return static_cast<double>(tv.tv_sec) + static_cast<double>(tv.tv_usec) * 1e-6; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// valgrind's summary line "==123== I   refs:      5,824,426,663". Scanned by hand rather than with std::regex:
// libstdc++ 12's regex compiler trips -Wmaybe-uninitialized under the sanitizer builds' -O1.
uint64_t instructions_from_log(const std::string& log) {
  for (size_t at = log.find("I "); at != std::string::npos; at = log.find("I ", at + 1)) {
    size_t i = log.find_first_not_of(' ', at + 1);
    if (i == std::string::npos || log.compare(i, 5, "refs:") != 0) continue;
    i = log.find_first_not_of(' ', i + 5);
    uint64_t n = 0;
    bool any = false;
    for (; i < log.size() && (std::isdigit(static_cast<unsigned char>(log[i])) || log[i] == ','); ++i) {
      if (log[i] == ',') continue;
      n = n * 10 + static_cast<uint64_t>(log[i] - '0');
      any = true;
    }
    if (any) return n;
  }
  return 0;
}

std::string fixed_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

int grid_columns(int mavs) { return std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(mavs))))); }

std::vector<std::string> bench_run_args(const BenchCase& c, const std::string& out_dir) {
  std::vector<std::string> args{"run", c.scenario, "--out", out_dir, "--quiet", "--threads", std::to_string(c.threads),
                                "--set", "vehicles.0.count=" + std::to_string(c.mavs),
                                "--set", "vehicles.0.columns=" + std::to_string(grid_columns(c.mavs))};
  if (c.duration_s > 0) {
    args.push_back("--set");
    args.push_back("duration_s=" + fixed_text(c.duration_s));
  }
  return args;
}

BenchResult run_bench_case(const std::string& exe, const BenchCase& c, const std::string& out_dir,
                           bool count_instructions) {
  std::vector<std::string> argv;
  if (count_instructions) argv = {"valgrind", "--tool=cachegrind", "--cache-sim=no", "--cachegrind-out-file=/dev/null"};
  argv.push_back(exe);
  for (auto& a : bench_run_args(c, out_dir)) argv.push_back(std::move(a));
  const std::string log_path = out_dir + ".log";
  const io::Stopwatch wall;
  const ChildExit child = spawn_and_wait(argv, log_path);
  BenchResult r;
  r.wall_s = wall.elapsed_s();
  if (!WIFEXITED(child.status) || WEXITSTATUS(child.status) != 0)
    throw std::runtime_error("the run of " + std::to_string(c.mavs) + " MAVs failed (exit status " +
                             std::to_string(WIFEXITED(child.status) ? WEXITSTATUS(child.status) : -1) + "), see " +
                             log_path);
  r.cpu_s = seconds(child.usage.ru_utime) + seconds(child.usage.ru_stime);
  r.peak_rss_kib = child.usage.ru_maxrss;  // Linux: kilobytes
  const auto summary = nlohmann::json::parse(read_text(out_dir + "/summary.json"), nullptr, false);
  if (summary.is_discarded() || !summary.contains("sim_time_s"))
    throw std::runtime_error(out_dir + "/summary.json: missing or unreadable");
  r.sim_s = summary["sim_time_s"].get<double>();
  r.packets_delivered = summary["packet_records_delivered"].get<uint64_t>();
  if (count_instructions) {
    r.instructions = instructions_from_log(read_text(log_path));
    if (r.instructions == 0) throw std::runtime_error("no instruction count from valgrind in " + log_path);
  }
  return r;
}

bool valgrind_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && access((dir + "/valgrind").c_str(), X_OK) == 0) return true;
  return false;
}

}  // namespace skyweave::apps
