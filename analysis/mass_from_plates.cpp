#include "mass_from_plates.hpp"

#include <cmath>
#include <cstdio>

#include "core/vec2.hpp"
#include "plate_contacts.hpp"
#include "plate_grf.hpp"

namespace og::api {
namespace {

constexpr int kFewestSamples = 5;

bool on_contact(const std::vector<PlateAssignment>& plates, Side foot, double t) {
  for (const PlateAssignment& p : plates)
    if (p.foot == foot && p.start_s - kPlateClockToleranceS <= t &&
        t <= p.end_s + kPlateClockToleranceS)
      return true;
  return false;
}

// Each foot in its stance at t (open at both ends: no load at the events) on a contact of its own.
bool plates_carry_all(const std::vector<PlateAssignment>& plates, const GaitEvents& e, double t) {
  const bool right =
      t < e.toe_off_r_s - kPlateClockToleranceS || t > e.stride_time_s + kPlateClockToleranceS;
  const bool left =
      t < e.toe_off_l_s - kPlateClockToleranceS || t > e.heel_strike_l_s + kPlateClockToleranceS;
  return (!right || on_contact(plates, Side::kRight, t)) &&
         (!left || on_contact(plates, Side::kLeft, t));
}

// The vertical force (N) of the feet on a contact of their own at sample i.
double plated_fy_n(const std::vector<PlateAssignment>& plates, const MeasuredGrf& reading,
                   double t) {
  double fy = 0;
  for (Side foot : {Side::kRight, Side::kLeft}) {
    const auto& m = reading[static_cast<int>(foot)];
    if (m && on_contact(plates, foot, t)) fy += m->force_n.y();
  }
  return fy;
}

// Whether the array's sample i is a whole reading above kPlateLoadedN.
bool array_loaded(const MeasuredFoot& f, std::size_t i) {
  const auto m = plate_reading(Vec2(f.fx_n[i], f.fy_n[i]),
                               Vec2(f.cop_rel_ankle_x_m[i], f.cop_rel_ankle_y_m[i]));
  return m && m->force_n.y() > kPlateLoadedN;
}

std::string fmt(const char* f, double v) {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::vector<PlateMassWindow> plate_mass_windows(const std::vector<PlateAssignment>& plates,
                                                const std::vector<MeasuredGrf>& readings,
                                                const std::vector<double>& time_s,
                                                const GaitEvents& events) {
  std::vector<PlateMassWindow> out;
  const std::pair<const char*, std::pair<double, double>> windows[] = {
      {"LTO-RTO", {events.toe_off_l_s, events.toe_off_r_s}},
      {"LHS-RHS", {events.heel_strike_l_s, events.stride_time_s}}};
  for (const auto& [name, ends] : windows) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < time_s.size() && i < readings.size(); ++i)
      if (ends.first - kPlateClockToleranceS <= time_s[i] &&
          time_s[i] <= ends.second + kPlateClockToleranceS)
        idx.push_back(i);
    if (idx.size() < kFewestSamples) continue;
    bool whole = true;
    for (std::size_t i : idx) whole = whole && plates_carry_all(plates, events, time_s[i]);
    if (!whole) continue;
    double impulse_n_s = 0;
    for (std::size_t k = 0; k + 1 < idx.size(); ++k) {
      const std::size_t i = idx[k], j = idx[k + 1];
      impulse_n_s += (plated_fy_n(plates, readings[i], time_s[i]) +
                      plated_fy_n(plates, readings[j], time_s[j])) /
                     2 * (time_s[j] - time_s[i]);
    }
    const double from = time_s[idx.front()], to = time_s[idx.back()];
    out.push_back({name, from, to, impulse_n_s / (to - from) / kGravity});
  }
  return out;
}

std::vector<PlateAssignment> array_contacts(const MeasuredFeet& feet, const GaitEvents& events) {
  std::vector<PlateAssignment> out;
  for (Side side : {Side::kRight, Side::kLeft}) {
    const auto& f = feet.foot[static_cast<int>(side)];
    if (!f) continue;
    const std::vector<double>& t = f->time_s;
    for (const auto& [first, last] :
         loaded_sample_runs(t.size(), [&](std::size_t i) { return array_loaded(*f, i); })) {
      if (shorter_than_a_stance(t, first, last) || within_swing(events, side, t[first], t[last]))
        continue;
      out.push_back(
          {side == Side::kRight ? "grf.right" : "grf.left", side, "given", t[first], t[last], 0});
    }
  }
  return out;
}

std::optional<Warning> mass_plates_warning(const std::vector<PlateMassWindow>& windows,
                                           double mass_kg, const std::string& source) {
  const PlateMassWindow* nearest = nullptr;
  for (const PlateMassWindow& w : windows)
    if (!nearest || std::abs(w.mass_kg - mass_kg) < std::abs(nearest->mass_kg - mass_kg))
      nearest = &w;
  if (!nearest || std::abs(nearest->mass_kg / mass_kg - 1) <= kMassDisagreesFraction)
    return std::nullopt;
  return Warning{
      "mass_disagrees_with_plates",
      "the body mass used, " + fmt("%.1f", mass_kg) + " kg (" + source +
          "), is not what the force plates carry: their mean vertical force / g from " +
          nearest->name + " (" + fmt("%.3f", nearest->from_s) + " to " +
          fmt("%.3f", nearest->to_s) + " s, every stance foot on a plate) reads " +
          fmt("%.1f", nearest->mass_kg) + " kg, " +
          fmt("%+.0f", 100 * (nearest->mass_kg / mass_kg - 1)) +
          " % (the method's worst on the public files is 7 %, the bound " +
          fmt("%.0f", 100 * kMassDisagreesFraction) +
          " %). Moments per kg scale with the mass: is it the subject's, in kg? The mass is "
          "used as given",
      "subject.mass_kg"};
}

}  // namespace og::api
