#pragma once
// Helpers for the mission tests: ConfigError message checks and test-data paths.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "skyweave/core/settings.hpp"

namespace skyweave::mission::test {

/// Runs `fn`, expects a ConfigError whose message contains every string in `parts`; returns the message.
inline std::string expect_config_error(const std::function<void()>& fn, const std::vector<std::string>& parts) {
  try {
    fn();
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
    return msg;
  }
  ADD_FAILURE() << "no ConfigError thrown";
  return {};
}

/// Absolute path of a file in the source tree (tests run with SKYWEAVE_SOURCE_DIR set, cwd = source dir).
inline std::string source_path(const std::string& relative) {
  const char* root = std::getenv("SKYWEAVE_SOURCE_DIR");
  return (root ? std::string(root) : std::string(".")) + "/" + relative;
}

}  // namespace skyweave::mission::test
