#include "run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "skyweave/core/settings.hpp"

namespace skyweave::apps {
namespace {

namespace fs = std::filesystem;

// What a run writes (engine::Recorder, the tlogs, traffic counters, ns-3 pcaps and traces); nothing else is touched.
bool is_run_output(const fs::path& p) {
  const std::string name = p.filename().string();
  const std::string ext = p.extension().string();
  return name == "events.csv" || name == "telemetry.csv" || name == "packets.csv" || name == "traffic.csv" ||
         name == "summary.json" || ext == ".tlog" || ext == ".pcap";
}

}  // namespace

RunFolder::RunFolder(const std::string& dir, const std::string& option) {
  const std::string what = option + " " + dir;
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(dir, ec);
  if (fs::is_symlink(link) && !fs::exists(dir, ec)) throw ConfigError(what + ": a symbolic link to nothing");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw ConfigError(what + ": exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(what + ": cannot create the run folder: " + ec.message());
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw ConfigError(what + ": cannot open the run folder: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw ConfigError(what + ": another skyweave run is writing into this folder; choose another --out");
  }
  if (::access(dir.c_str(), W_OK) != 0) throw ConfigError(what + ": the run folder is not writable");
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file() || !is_run_output(entry.path())) continue;
    fs::remove(entry.path(), ec);
    if (ec) throw ConfigError(what + ": cannot remove " + entry.path().string() + " of an earlier run: " + ec.message());
    ++replaced_;
  }
}

RunFolder::~RunFolder() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace skyweave::apps
