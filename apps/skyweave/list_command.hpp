#pragma once
// `skyweave list [--markdown]`: the registered missions with their declared parameters, and the network models.
#include <string>
#include <vector>

namespace skyweave::apps {

/// Plain text for people; `markdown` prints the missions' parameter tables README.md carries instead.
int list_registered(const std::vector<std::string>& missions, bool markdown);

}  // namespace skyweave::apps
