#pragma once
#include <CLI/CLI.hpp>

namespace skyweave::apps {

/// `skyweave analyze link|end-to-end ...`: the paper's tables from run folders.
void add_analyze_command(CLI::App& app);

}  // namespace skyweave::apps
