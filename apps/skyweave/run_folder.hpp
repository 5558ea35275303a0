#pragma once
// The folder a run writes into, claimed before anything is written: a path that cannot be a folder (an existing file,
// a path under a file, a dangling symlink, an unwritable parent) is a ConfigError naming --out, not an uncaught
// filesystem_error; a folder another skyweave run is writing into is refused (an advisory flock(2) on the folder
// itself, so no lock file joins the outputs); the outputs of an earlier run in it are removed, and said so, so no
// stale file is mistaken for this run's.
#include <string>

namespace skyweave::apps {

class RunFolder {
 public:
  /// Creates `dir` if needed and locks it for this process. `option` names the flag in errors ("--out").
  RunFolder(const std::string& dir, const std::string& option);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  /// Files of an earlier run that were removed.
  int replaced() const { return replaced_; }

 private:
  int fd_ = -1;
  int replaced_ = 0;
};

}  // namespace skyweave::apps
