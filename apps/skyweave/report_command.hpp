#pragma once
#include <CLI/CLI.hpp>

namespace skyweave::apps {

/// `skyweave report RUN_DIR [--out FILE]`: one self-contained report.html with the run's plots.
void add_report_command(CLI::App& app);

}  // namespace skyweave::apps
