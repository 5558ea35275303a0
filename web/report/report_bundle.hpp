#pragma once
// The run report's page, bundled from web/report/ at build time (web/report/CMakeLists.txt).
#include <string_view>

namespace skyweave {

/// The page's HTML with @@SKYWEAVE_REPORT_DATA@@ where the run's data goes; empty when this build has no report.
std::string_view report_template();

}  // namespace skyweave
