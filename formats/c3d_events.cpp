#include "c3d_events.hpp"

#include <algorithm>
#include <cmath>

namespace og::api {
namespace {

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

}  // namespace

std::optional<FileEvents> events_from_c3d(const C3dFile& f) {
  const C3dParameter* contexts = f.parameter("EVENT:CONTEXTS");
  const C3dParameter* labels = f.parameter("EVENT:LABELS");
  const C3dParameter* times = f.parameter("EVENT:TIMES");
  if (!contexts || !labels || !times) return std::nullopt;
  std::size_t n = std::min(contexts->strings.size(), labels->strings.size());
  n = std::min(n, times->numbers.size() / 2);
  if (const C3dParameter* used = f.parameter("EVENT:USED"); used && !used->numbers.empty())
    n = std::min(n, static_cast<std::size_t>(std::max(0.0, used->numbers[0])));
  FileEvents e;
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string side = lower(contexts->strings[i]), label = lower(labels->strings[i]);
    const double t = 60 * times->numbers[2 * i] + times->numbers[2 * i + 1];
    if (!std::isfinite(t) || (side != "right" && side != "left")) continue;
    const int k = side == "right" ? 0 : 1;
    if (label == "foot strike")
      e.heel_strike_s[k].push_back(t);
    else if (label == "foot off")
      e.toe_off_s[k].push_back(t);
    else
      continue;
    any = true;
  }
  if (!any) return std::nullopt;
  for (int k = 0; k < 2; ++k) {
    std::sort(e.heel_strike_s[k].begin(), e.heel_strike_s[k].end());
    std::sort(e.toe_off_s[k].begin(), e.toe_off_s[k].end());
  }
  return e;
}

}  // namespace og::api
