#include "c3d_events.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/gait_events.hpp"

namespace og::api {
namespace {

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

enum class Kind { kNone, kStrike, kOff };

Kind kind_of(const std::string& name) {
  for (const char* n : {"foot strike", "heel strike", "initial contact", "hs", "fs", "ic"})
    if (name == n) return Kind::kStrike;
  for (const char* n : {"foot off", "toe off", "to", "fo"})
    if (name == n) return Kind::kOff;
  return Kind::kNone;
}

// The foot (0 right, 1 left, -1 neither) and the kind of one event. Nexus writes the side as its
// context and "Foot Strike"/"Foot Off" as its label; other labs' software puts the side in the
// label under a "General" context ("RHS", "LTO": Simu_Marche_Casadi's trials; "Right Foot
// Strike"), or a "Heel Strike"/"Toe Off" label.
std::pair<int, Kind> event_of(const std::string& context, const std::string& label) {
  if (context == "right" || context == "left")
    if (const Kind k = kind_of(label); k != Kind::kNone) return {context == "right" ? 0 : 1, k};
  for (const auto& [prefix, foot] : {std::pair{"right ", 0},
                                     {"left ", 1},
                                     {"right_", 0},
                                     {"left_", 1},
                                     {"r ", 0},
                                     {"l ", 1},
                                     {"r", 0},
                                     {"l", 1}}) {
    const std::string p = prefix;
    if (label.size() > p.size() && label.compare(0, p.size(), p) == 0)
      if (const Kind k = kind_of(label.substr(p.size())); k != Kind::kNone) return {foot, k};
  }
  return {-1, Kind::kNone};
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
    const auto [k, kind] = event_of(lower(contexts->strings[i]), lower(labels->strings[i]));
    const double t = 60 * times->numbers[2 * i] + times->numbers[2 * i + 1];
    if (!std::isfinite(t) || k < 0 || kind == Kind::kNone) continue;
    (kind == Kind::kStrike ? e.heel_strike_s : e.toe_off_s)[k].push_back(t);
    any = true;
  }
  if (!any) return std::nullopt;
  for (int k = 0; k < 2; ++k) {
    std::sort(e.heel_strike_s[k].begin(), e.heel_strike_s[k].end());
    std::sort(e.toe_off_s[k].begin(), e.toe_off_s[k].end());
  }
  return e;
}

std::optional<FileEvents> usable_file_events(std::optional<FileEvents> events,
                                             const std::vector<double>& time_s,
                                             std::vector<Warning>& warnings,
                                             const std::string& field) {
  if (!events || time_s.empty()) return events;
  const double t0 = time_s.front(), t1 = time_s.back();
  BothFeetEvents within;
  for (int k = 0; k < 2; ++k) {
    for (double t : events->heel_strike_s[k])
      if (t >= t0 && t <= t1) within[k].heel_strike_s.push_back(t);
    for (double t : events->toe_off_s[k])
      if (t >= t0 && t <= t1) within[k].toe_off_s.push_back(t);
  }
  if (!complete_strides(within).empty() || !complete_strides({within[1], within[0]}).empty())
    return events;  // a right stride, or a left one (analysed mirrored)
  const auto count = [](const std::vector<double>& v, const char* what) {
    return std::to_string(v.size()) + " " + what;
  };
  warnings.push_back(
      {"file_events_incomplete",
       "the file's EVENT group holds no complete stride within the trial's frames (" +
           count(within[0].heel_strike_s, "right and ") +
           count(within[1].heel_strike_s, "left Foot Strike, ") +
           count(within[0].toe_off_s, "right and ") + count(within[1].toe_off_s, "left Foot Off") +
           "; a stride needs a right strike, a left off, a left strike, a right off and the next "
           "right strike, or the same from a left strike): the stride's events were detected "
           "from the kinematics instead; give 'kinematics.events' to name them",
       field});
  return std::nullopt;
}

}  // namespace og::api
