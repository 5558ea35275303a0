#include "report_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "report_bundle.hpp"
#include "skyweave/analysis/report_data.hpp"

namespace skyweave::apps {
namespace {

constexpr std::string_view kDataMarker = "@@SKYWEAVE_REPORT_DATA@@";

struct ReportArgs {
  std::string run_dir;
  std::string out;  // default RUN_DIR/report.html
};

// JSON inside <script type="application/json">: no '<' may reach the HTML parser ("</script>" or "<!--" in a log
// line would end or alter the element), so every '<' becomes the JSON escape \u003c (RFC 8259 section 7).
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

// Writes beside the target and renames, so a failed or interrupted report never leaves half a file.
void write_whole(const std::string& path, std::string_view head, const std::string& data, std::string_view tail) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ConfigError(path + ": cannot create output file");
    out << head << data << tail;
    out.close();
    if (!out) {
      std::filesystem::remove(tmp);
      throw ConfigError(path + ": cannot write output file");
    }
  }
  std::filesystem::rename(tmp, path);
}

int write_report(const ReportArgs& args) {
  const std::string_view page = report_template();
  if (page.empty()) {
    std::cerr << "skyweave: this build has no report (built without node and npm; rebuild with them installed, or with "
                 "-DSKYWEAVE_WITH_REPORT=ON)\n";
    return 2;
  }
  try {
    std::error_code ec;
    if (!std::filesystem::is_directory(args.run_dir, ec))
      throw ConfigError(args.run_dir + ": not a directory (expected a skyweave run folder)");
    const auto run = analysis::load_run(args.run_dir);
    const auto telemetry = analysis::load_telemetry(args.run_dir);
    const std::string data = script_safe(analysis::report_json(run, telemetry));
    const size_t at = page.find(kDataMarker);
    if (at == std::string_view::npos) throw std::logic_error("report template has no data marker");
    const std::string out = args.out.empty() ? args.run_dir + "/report.html" : args.out;
    write_whole(out, page.substr(0, at), data, page.substr(at + kDataMarker.size()));
    std::printf("report: %s (%.1f MB, %zu MAVs)\n", out.c_str(),
                static_cast<double>(std::filesystem::file_size(out)) / 1e6, telemetry.mavs.size());
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "skyweave: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* report = app.add_subcommand("report", "Write a run folder's report.html: timeline, flight and network plots (opens offline)");
  report->add_option("run_dir", args->run_dir, "Run folder (skyweave run --out)")->required();
  report->add_option("--out", args->out, "Output HTML file (default RUN_DIR/report.html)");
  report->final_callback([args] {
    if (const int rc = write_report(*args)) throw CLI::RuntimeError(rc);
  });
}

}  // namespace skyweave::apps
