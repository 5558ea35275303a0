#include "sweep_plan.hpp"

#include <algorithm>
#include <charconv>
#include <set>

#include "skyweave/core/settings.hpp"

namespace skyweave::apps {
namespace {

uint64_t parse_one_seed(const std::string& text, const std::string& item) {
  uint64_t seed = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, seed);
  if (text.empty() || ec != std::errc() || ptr != end)
    throw ConfigError("--seeds " + item + ": expected N or A..B with seeds 0 .. 2^64-1, got '" + text + "'");
  return seed;
}

// folder-name-safe spelling of a value: unreadable characters become '_'
std::string slug(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '+' || c == '-';
    out += keep ? c : '_';
  }
  return out;
}

std::string run_name(std::size_t index, std::size_t count, const std::vector<SweepAxis>& axes,
                     const std::vector<std::string>& values, uint64_t seed) {
  std::string number = std::to_string(index);
  const std::size_t width = std::max<std::size_t>(3, std::to_string(count - 1).size());
  number.insert(0, width - number.size(), '0');
  std::string middle;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    middle.append("-").append(slug(axes[a].key)).append("=").append(slug(values[a]));
  }
  constexpr std::size_t kMaxMiddle = 100;  // the index keeps names unique; the rest is for people
  if (middle.size() > kMaxMiddle) middle.resize(kMaxMiddle);
  return number + middle + "-seed" + std::to_string(seed);
}

}  // namespace

std::vector<std::string> split_sweep_values(const std::string& list, const std::string& option) {
  std::vector<std::string> out;
  std::string current;
  std::string open;  // the brackets still open, innermost last
  char quote = 0;
  for (const char c : list) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '{' || c == '[') {
      open += c == '{' ? '}' : ']';
    } else if (c == '}' || c == ']') {
      if (open.empty() || open.back() != c) throw ConfigError(option + ": unbalanced '" + std::string(1, c) + "'");
      open.pop_back();
    } else if (c == ',' && open.empty()) {
      out.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  if (quote || !open.empty()) throw ConfigError(option + ": unclosed " + (quote ? "quote" : "bracket"));
  out.push_back(current);
  for (const auto& v : out)
    if (v.empty()) throw ConfigError(option + ": empty value (values are separated by single commas)");
  return out;
}

SweepAxis parse_sweep_axis(const std::string& text) {
  const std::string option = "--set " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError(option + ": expected key=v1,v2,...");
  SweepAxis axis{text.substr(0, eq), {}};
  if (eq + 1 == text.size()) throw ConfigError(option + ": empty value list; expected key=v1,v2,...");
  if (axis.key == "seed") throw ConfigError(option + ": sweep seeds with --seeds A..B, not --set seed=");
  axis.values = split_sweep_values(text.substr(eq + 1), option);
  return axis;
}

std::vector<uint64_t> parse_seed_list(const std::string& text) {
  std::vector<uint64_t> seeds;
  std::set<uint64_t> seen;
  for (const auto& item : split_sweep_values(text, "--seeds " + text)) {
    const auto dots = item.find("..");
    const uint64_t first = parse_one_seed(item.substr(0, dots), item);
    const uint64_t last = dots == std::string::npos ? first : parse_one_seed(item.substr(dots + 2), item);
    if (last < first) throw ConfigError("--seeds " + item + ": the range is empty (" + std::to_string(first) + " > " +
                                        std::to_string(last) + ")");
    if (last - first >= kMaxSweepRuns)
      throw ConfigError("--seeds " + item + ": more than " + std::to_string(kMaxSweepRuns) + " seeds");
    for (uint64_t s = first;; ++s) {
      if (!seen.insert(s).second) throw ConfigError("--seeds " + text + ": seed " + std::to_string(s) + " given twice");
      seeds.push_back(s);
      if (s == last) break;  // written so, because last may be 2^64-1
    }
  }
  return seeds;
}

std::vector<SweepRun> plan_runs(const std::vector<SweepAxis>& axes, const std::vector<uint64_t>& seeds) {
  std::size_t count = seeds.size();
  for (const auto& axis : axes) {
    if (axis.values.empty() || count > kMaxSweepRuns / axis.values.size())
      throw ConfigError("the sweep has more than " + std::to_string(kMaxSweepRuns) + " runs (or none)");
    count *= axis.values.size();
  }
  if (count == 0 || count > kMaxSweepRuns)
    throw ConfigError("the sweep has more than " + std::to_string(kMaxSweepRuns) + " runs (or none)");
  std::vector<SweepRun> runs;
  runs.reserve(count);
  std::vector<std::size_t> digit(axes.size(), 0);  // mixed-radix counter over the axes, the last fastest
  for (std::size_t combination = 0; runs.size() < count; ++combination) {
    std::vector<std::string> values;
    for (std::size_t a = 0; a < axes.size(); ++a) values.push_back(axes[a].values[digit[a]]);
    for (const uint64_t seed : seeds) {
      const std::size_t index = runs.size();
      runs.push_back({index, run_name(index, count, axes, values, seed), values, seed});
    }
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++digit[a] < axes[a].values.size()) break;
      digit[a] = 0;
    }
  }
  return runs;
}

std::vector<std::string> run_arguments(const SweepPlan& plan, const SweepRun& run, const std::string& run_dir) {
  std::vector<std::string> args{"run", plan.scenario, "--out", run_dir, "--seed", std::to_string(run.seed),
                                "--quiet", "--no-gcs", "--threads", plan.options.threads};
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    args.push_back("--set");
    args.push_back(plan.axes[a].key + "=" + run.values[a]);
  }
  if (plan.options.no_tlog) args.push_back("--no-tlog");
  for (const auto& lib : plan.options.missions) {
    args.push_back("--missions");
    args.push_back(lib);
  }
  return args;
}

}  // namespace skyweave::apps
