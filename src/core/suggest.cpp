#include "skyweave/core/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace skyweave {

size_t edit_distance(std::string_view a, std::string_view b) {
  // optimal string alignment (Levenshtein plus transposition of neighbours, as git's "did you mean" counts it):
  // swapped letters are the commonest typo. Three rows; names are short, so this is cheap over hundreds of names.
  const auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  std::vector<size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1])) cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& candidates) {
  const size_t limit = std::clamp<size_t>(word.size() / 3, 1, 3);
  std::vector<std::pair<size_t, std::string_view>> close;
  for (const std::string_view c : candidates) {
    const size_t d = edit_distance(word, c);
    if (d <= limit) close.emplace_back(d, c);
  }
  if (close.empty()) return "";
  std::stable_sort(close.begin(), close.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::string out = " (did you mean ";
  for (size_t i = 0; i < close.size() && i < 3; ++i) {
    if (i > 0) out += i + 1 == std::min<size_t>(close.size(), 3) ? " or " : ", ";
    out += close[i].second;
  }
  return out + "?)";
}

}  // namespace skyweave
