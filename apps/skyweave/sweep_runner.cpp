#include "sweep_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "skyweave/core/settings.hpp"
#include "stop_signals.hpp"
#include "sweep_files.hpp"

extern char** environ;

namespace skyweave::apps {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  const SweepRun* run;
  Clock::time_point started;
};

void on_child(int) {}  // SIGCHLD only has to end sigsuspend

// the signals the loop waits for; blocked outside sigsuspend, so none slips in between a check and the wait
sigset_t loop_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  return set;
}

// A child starts with an empty signal mask and default handlers (the parent blocks and catches these).
class SpawnAttributes {
 public:
  SpawnAttributes() {
    posix_spawnattr_init(&attr_);
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&defaults, s);
    posix_spawnattr_setsigmask(&attr_, &none);
    posix_spawnattr_setsigdefault(&attr_, &defaults);
    posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  }
  ~SpawnAttributes() { posix_spawnattr_destroy(&attr_); }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
  const posix_spawnattr_t* get() const { return &attr_; }

 private:
  posix_spawnattr_t attr_;
};

// starts `bin run ...` for `run`; returns its pid, or -1 with a record already written when it could not start
pid_t start_run(const SweepPlan& plan, const std::string& dir, const std::string& bin, const SweepRun& run,
                const SpawnAttributes& attributes) {
  std::error_code ec;
  std::filesystem::remove(sweep_record_path(dir, run), ec);  // a record left by an earlier attempt is not this one's
  std::filesystem::create_directories(sweep_run_dir(dir, run), ec);
  if (ec) throw ConfigError(sweep_run_dir(dir, run) + ": cannot create the run folder: " + ec.message());
  const std::string log = sweep_run_log_path(dir, run);

  std::vector<std::string> args{bin};
  for (auto& a : run_arguments(plan, run, sweep_run_dir(dir, run))) args.push_back(std::move(a));
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, bin.c_str(), &files, attributes.get(), argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (err != 0) {
    std::fprintf(stderr, "skyweave: sweep: cannot start %s for run %s: %s\n", bin.c_str(), run.name.c_str(),
                 std::strerror(err));
    write_run_record(dir, run, {127, "", 0.0});  // the shell's "could not execute"
    return -1;
  }
  return pid;
}

SweepRunRecord record_of(int status, int forwarded, double wall_s) {
  SweepRunRecord r;
  r.wall_s = wall_s;
  if (WIFSIGNALED(status)) {
    r.exit_status = 128 + WTERMSIG(status);
    r.signal = signal_name(WTERMSIG(status));
  } else {
    r.exit_status = WEXITSTATUS(status);
    if (forwarded && r.exit_status == exit_status_for_signal(forwarded)) r.signal = signal_name(forwarded);
  }
  return r;
}

}  // namespace

int run_sweep(const SweepPlan& plan, const std::string& dir, const std::string& bin,
              const std::vector<std::size_t>& indices, unsigned jobs,
              const std::function<void(const SweepTally&)>& on_change) {
  catch_stop_signals();
  struct sigaction child{};
  child.sa_handler = on_child;
  sigemptyset(&child.sa_mask);
  sigaction(SIGCHLD, &child, nullptr);
  const sigset_t waited = loop_signals();
  sigset_t outside;
  sigprocmask(SIG_BLOCK, &waited, &outside);
  sigset_t while_waiting = outside;
  for (int s : {SIGCHLD, SIGINT, SIGTERM, SIGHUP}) sigdelset(&while_waiting, s);

  const SpawnAttributes attributes;
  std::map<pid_t, Running> running;
  SweepTally tally;
  tally.total = indices.size();
  std::size_t next = 0;
  int forwarded = 0;
  for (;;) {
    const int sig = stop_signal();
    if (sig && !forwarded) {
      for (const auto& [pid, r] : running) ::kill(pid, sig);
      forwarded = sig;
    }
    while (!sig && running.size() < jobs && next < indices.size()) {
      const SweepRun& run = plan.runs.at(indices[next++]);
      const pid_t pid = start_run(plan, dir, bin, run, attributes);
      if (pid < 0) {
        ++tally.ended;
        ++tally.failed;
      } else {
        running.emplace(pid, Running{&run, Clock::now()});
      }
      tally.running = running.size();
      on_change(tally);
    }
    bool reaped = false;
    int status = 0;
    for (pid_t pid; (pid = ::waitpid(-1, &status, WNOHANG)) > 0;) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const double wall_s = std::chrono::duration<double>(Clock::now() - it->second.started).count();
      const SweepRunRecord rec = record_of(status, forwarded, wall_s);
      write_run_record(dir, *it->second.run, rec);
      running.erase(it);
      ++tally.ended;
      if (rec.exit_status != 0) ++tally.failed;
      tally.running = running.size();
      on_change(tally);
      reaped = true;
    }
    if (running.empty() && (sig || next == indices.size())) break;
    if (!reaped) sigsuspend(&while_waiting);  // until a child ends or a stop signal arrives
  }
  sigprocmask(SIG_SETMASK, &outside, nullptr);
  return forwarded ? forwarded : stop_signal().load();
}

}  // namespace skyweave::apps
