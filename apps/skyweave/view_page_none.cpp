// A build without the web view (SKYWEAVE_WITH_VIEW off: no Node.js/npm to bundle web/view at build time).
#include "view_page.hpp"

namespace skyweave::apps {

bool have_view_page() { return false; }
std::string_view view_page() { return {}; }

}  // namespace skyweave::apps
