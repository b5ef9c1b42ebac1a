#include "plate_grf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/foot_positions.hpp"
#include "core/periodic_lowpass.hpp"
#include "plate_contacts.hpp"
#include "sampled_series.hpp"

namespace og::api {
namespace {

constexpr double kLoadedBw = 0.05;  // a filtered foot force counts from this (grf_plausibility)
constexpr int kMinGrid = 200, kMaxGrid = 1000;  // filter grid intervals over the stride

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

const char* side_name(Side s) { return s == Side::kRight ? "right" : "left"; }

// A loaded interval of one plate as the file holds it (samples first..last), which may begin
// before the stride or end after it; in_first..in_last: its samples within the stride.
struct Contact {
  std::size_t plate, first, last, in_first, in_last;
};

// A loaded run's onset and release where the force leaves and reaches the plate's floor, not where
// it crosses kPlateLoadedN: the force rising from zero before that threshold is the foot's too.
// With the interval cut at 20 N, a stride whose heel strike fell between the rise and the threshold
// read zero at its first sample, where the filtered force was already 97 N (gait-pig), and that
// filtered force from its second (docs/stride_edges.md). Walked back while the force still falls,
// and for no longer than kRiseS, so that a plate's drifting zero is not taken for a rise.
std::pair<std::size_t, std::size_t> rise_and_fall(const std::vector<double>& t,
                                                  const std::vector<double>& fy, std::size_t first,
                                                  std::size_t last) {
  constexpr double kRiseS = 0.05;
  std::size_t on = first, off = last;
  while (on > 0 && fy[on - 1] > 0 && fy[on - 1] < fy[on] && t[first] - t[on - 1] <= kRiseS) --on;
  while (off + 1 < t.size() && fy[off + 1] > 0 && fy[off + 1] < fy[off] &&
         t[off + 1] - t[last] <= kRiseS)
    ++off;
  return {on, off};
}

// A plate's loaded runs (above kPlateLoadedN, from the rise to the fall), as samples first..last:
// a run whose onset meets the one before's release (the force dipped under the threshold and rose
// again before reaching the floor) is the same contact; a contact shorter than a stance (not cut
// by the file's ends) is no foot's (plate_contacts.hpp).
std::vector<std::pair<std::size_t, std::size_t>> loaded_runs(const std::vector<double>& t,
                                                             const std::vector<double>& fy) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (const auto& [first, last] :
       loaded_sample_runs(t.size(), [&](std::size_t i) { return fy[i] > kPlateLoadedN; })) {
    const auto run = rise_and_fall(t, fy, first, last);
    if (!runs.empty() && run.first <= runs.back().second + 1)
      runs.back().second = run.second;
    else
      runs.push_back(run);
  }
  std::erase_if(runs, [&](const auto& r) { return shorter_than_a_stance(t, r.first, r.second); });
  return runs;
}

std::vector<Contact> contacts_in(const PlateGrfInput& in, double t0, double t1) {
  t0 -= kPlateClockToleranceS, t1 += kPlateClockToleranceS;
  const auto& t = in.time_s;
  std::vector<Contact> out;
  for (std::size_t p = 0; p < in.plates.size(); ++p)
    for (const auto& [onset, release] : loaded_runs(t, in.plates[p].fy_n)) {
      Contact c{p, onset, release, onset, release};
      while (c.in_first <= c.last && t[c.in_first] < t0) ++c.in_first;
      while (c.in_last > c.in_first && t[c.in_last] > t1) --c.in_last;
      if (c.in_first <= c.last && t[c.in_first] <= t1) out.push_back(c);
    }
  return out;
}

// The foot's centre on the floor, midway between its heel and toe.
double foot_centre_x(const Body& body, const KinematicSample& ks, Side side) {
  const FootPositions f = foot_positions(body, ks, side);
  return 0.5 * (f.heel_m.x() + f.toe_m.x());
}

// A plate named for a foot: the foot its name says. The name's words, split at '_' and '.' in
// any case: l_ground_force, ground_force_r (OpenSim), R_ground_force (OpenCap), r.gr_force (BTS),
// calcn_r_force (AddBiomechanics), ground_force_right.
std::optional<Side> foot_in_name(const std::string& stem) {
  std::optional<Side> side;
  std::string word;
  for (std::size_t i = 0; i <= stem.size(); ++i) {
    if (i < stem.size() && stem[i] != '_' && stem[i] != '.') {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(stem[i])));
      continue;
    }
    const std::optional<Side> says = word == "r" || word == "right"  ? std::optional(Side::kRight)
                                     : word == "l" || word == "left" ? std::optional(Side::kLeft)
                                                                     : std::nullopt;
    if (says && side && *says != *side) return std::nullopt;  // names both: no evidence
    if (says) side = says;
    word.clear();
  }
  return side;
}

void check_mapping(const PlateGrfInput& in) {
  if (in.plate_to_foot.empty()) return;
  std::string names;
  for (const auto& p : in.plates) {
    names += (names.empty() ? "" : ", ") + p.name;
    if (!in.plate_to_foot.contains(p.name))
      throw RequestError("invalid_value", "grf.plate_to_foot",
                         "'grf.plate_to_foot' does not map the file's plate '" + p.name +
                             "': map every plate to right, left or none");
  }
  for (const auto& mapped : in.plate_to_foot) {
    const std::string& name = mapped.first;
    if (std::none_of(in.plates.begin(), in.plates.end(),
                     [&](const PlateSeries& p) { return p.name == name; }))
      throw RequestError("invalid_value", "grf.plate_to_foot." + name,
                         "the file has no plate '" + name + "' (its plates: " + names + ")");
  }
}

// Who gets one contact, and why.
PlateAssignment assign(const PlateGrfInput& in, const Contact& c, const GaitKinematics& kin,
                       const Body& body, double t0) {
  const PlateSeries& plate = in.plates[c.plate];
  PlateAssignment a;
  a.plate = plate.name;
  a.start_s = std::max(0.0, in.time_s[c.in_first] - t0);  // within the clock tolerance: 0
  a.end_s = in.time_s[c.in_last] - t0;
  std::array<double, 2> distance{};
  for (std::size_t i = c.in_first; i <= c.in_last; ++i) {
    const KinematicSample ks = kin.at(in.time_s[i] - t0);
    for (Side side : {Side::kRight, Side::kLeft})
      distance[static_cast<int>(side)] +=
          std::abs(plate.cop_x_m[i] - foot_centre_x(body, ks, side)) /
          static_cast<double>(c.in_last - c.in_first + 1);
  }
  if (std::find(in.left_out.begin(), in.left_out.end(), plate.name) != in.left_out.end()) {
    a.decided_by = "left_out";
  } else if (const auto it = in.plate_to_foot.find(plate.name); it != in.plate_to_foot.end()) {
    a.foot = it->second;
    a.decided_by = "given";
  } else {
    a.foot = distance[0] <= distance[1] ? Side::kRight : Side::kLeft;
    a.decided_by = "nearest_foot";
  }
  if (a.foot) a.mean_distance_m = distance[static_cast<int>(*a.foot)];
  return a;
}

// A placed contact left out, as a lab marks a plate strike invalid, and why (after its times).
void leave_out(PlateAssignment& a, const std::string& why, const std::string& field,
               std::vector<Warning>& warnings) {
  warnings.push_back(
      {"plate_left_out",
       "plate '" + a.plate + "' from " + fmt(a.start_s) + " to " + fmt(a.end_s) + " s: " + why,
       field});
  a.foot.reset();
  a.decided_by = "left_out";
}

// A contact the nearest-foot rule placed whose centre of pressure lies, on average over the
// contact, further from that foot's centre than the foot is long (heel to toe) is no foot's: the
// CoP of a load on a foot lies on it, within half that length of its centre. Summed with the
// foot's own plate it passes every check on the foot's series, as a far load only pulls the sum's
// CoP a little: gait-pig-nz's plate_3, loaded with no foot on it (20-140 N, cross-talk from
// plate_2 by docs/c3d_reader.md; its CoP 0.38 m from the right foot), added that load to the right
// foot's plate_2 from 0.31 s, after the left foot's real contact on it at the stride's start
// (docs/clinical_c3d.md). Such a
// contact alone is left out (the plate's others stand), as a lab marks a plate strike invalid,
// while another contact stays under a foot; when every placed contact is that far the finding is
// the file's or the request's (millimetres for metres, another lab frame) and the checks on the
// feet refuse it as before. A plate the request mapped is taken as given.
void leave_out_far_contacts(const PlateGrfInput& in, std::vector<PlateAssignment>& contacts,
                            const Body& body, std::vector<Warning>& warnings) {
  const double foot_m = (body.foot.toe_m - body.foot.heel_m).norm();
  const auto far = [&](const PlateAssignment& a) {
    return a.foot && a.decided_by == "nearest_foot" && a.mean_distance_m > foot_m;
  };
  if (std::none_of(contacts.begin(), contacts.end(),
                   [&](const PlateAssignment& a) { return a.foot && !far(a); }))
    return;
  for (PlateAssignment& a : contacts)
    if (far(a))
      leave_out(a,
                "its centre of pressure lies on average " + fmt(a.mean_distance_m) +
                    " m from the nearest foot's (" + side_name(*a.foot) +
                    ") centre, further than the foot is long (" + fmt(foot_m) +
                    " m), so no foot stands on it as it reads (cross-talk from another plate, a "
                    "zero offset, or another body's load). Left out: no grf.plate_to_foot mapped "
                    "it; map it there to insist",
                in.field, warnings);
}

// A contact the events put wholly in its foot's swing is no stance: a plate's drift or the
// swinging foot brushing it (MH's plate_1, plate_contacts.hpp). Left out, with a warning, whoever
// placed it: by the events the analysis solves, that foot is in the air.
void leave_out_contacts_in_swing(const PlateGrfInput& in, const std::vector<Contact>& found,
                                 std::vector<PlateAssignment>& contacts, const GaitEvents& events,
                                 double t0, std::vector<Warning>& warnings) {
  for (std::size_t k = 0; k < found.size(); ++k) {
    PlateAssignment& a = contacts[k];
    const double from = in.time_s[found[k].first] - t0, to = in.time_s[found[k].last] - t0;
    if (!a.foot || !within_swing(events, *a.foot, from, to)) continue;
    leave_out(a,
              "loaded while the " + std::string(side_name(*a.foot)) +
                  " foot it lies under is in its swing by the events, so no foot stands on it (a "
                  "drifting zero, or the swinging foot brushing the plate). Left out",
              in.field, warnings);
  }
}

// A series over one stretch of the file, low-pass filtered as the kinematics are (the same gain),
// its ends not wrapped onto each other: it is extended beyond each end for two cutoff periods (or
// the stretch's length), by zeros where the series is known to be zero there (a plate before its
// onset, after its release) or else by its odd reflection, x(a - u) = 2 x(a) - x(a + u), as
// filtfilt pads (a file's first or last frame; the CoP, defined under load only), and the
// periodic filter runs over that.
class StretchSignal {
 public:
  // zero_beyond[0], [1]: the series is zero before its start (after its end) rather than reflected.
  StretchSignal(const std::vector<double>& t, const std::vector<double>& x,
                const PlateFilter& filter, std::array<bool, 2> zero_beyond = {false, false})
      : start_(t.front()), end_(t.back()) {
    const double cutoff_hz = filter.cutoff_hz;
    if (!(cutoff_hz > 0)) {  // raw: at the frames within the stretch, and at its two ends
      at_frames(t, x, filter.frame_times_s);
      return;
    }
    if (t.size() < kMinSamples || !(end_ > start_)) {  // too short to filter: as it is
      raw_t_ = t, raw_ = x;
      return;
    }
    const int n = static_cast<int>(std::min<std::size_t>(t.size() - 1, kMaxGrid));
    const std::vector<double> u = resample_uniform(t, x, n);
    const double dt = (end_ - start_) / n;
    const int pad = std::min(n, static_cast<int>(std::ceil(2.0 / cutoff_hz / dt)));
    std::vector<double> padded;
    for (int k = pad; k >= 1; --k) padded.push_back(zero_beyond[0] ? 0.0 : 2 * u.front() - u[k]);
    padded.insert(padded.end(), u.begin(), u.end());
    for (int k = 1; k <= pad; ++k) padded.push_back(zero_beyond[1] ? 0.0 : 2 * u.back() - u[n - k]);
    offset_ = pad * dt;
    signal_.emplace(padded, (n + 2 * pad) * dt, cutoff_hz);
  }
  // The filtered value at time t of the file's clock; held at the stretch's ends beyond them.
  double at(double t) const {
    t = std::clamp(t, start_, end_);
    return signal_ ? signal_->at(t - start_ + offset_).value : interpolate(raw_t_, raw_, t);
  }

 private:
  // The raw series at each frame time strictly inside the stretch and at its ends (a contact's
  // onset and release, where its force leaves and reaches the floor), linear between them.
  void at_frames(const std::vector<double>& t, const std::vector<double>& x,
                 const std::vector<double>& frames) {
    if (frames.empty()) {
      raw_t_ = t, raw_ = x;
      return;
    }
    raw_t_ = {start_}, raw_ = {x.front()};
    for (double f : frames)
      if (f > start_ && f < end_) raw_t_.push_back(f), raw_.push_back(interpolate(t, x, f));
    if (end_ > start_) raw_t_.push_back(end_), raw_.push_back(x.back());
  }
  static constexpr std::size_t kMinSamples = 5, kMaxGrid = 400;
  double start_, end_, offset_ = 0;
  std::optional<PeriodicSignal> signal_;
  std::vector<double> raw_t_, raw_;
};

// One contact's force and CoP from the file's own frames (beyond the stride's edges too), read
// within the contact only. The force is filtered with the unloaded plate's zeros beside it (as a
// filter over the recording would), so that it has the kinematics' frequency content, but what
// the filter spreads before the onset and after the release is dropped: the plate carries no
// load there and the foot may not be over it. The CoP is defined only under load: it is filtered
// over the samples where the plate carries more than kCopN (below that a plate's CoP is mostly
// its noise) and held beyond them. Filtering the stride cut from the file as periodic instead
// wrapped the load at one edge onto the other, where the foot stood a stride length away.
class ContactSignal {
 public:
  ContactSignal(const PlateGrfInput& in, const Contact& c, const PlateFilter& filter)
      : start_(in.time_s[c.first]), end_(in.time_s[c.last]) {
    const auto& p = in.plates[c.plate];
    const auto slice = [&](const std::vector<double>& v, std::size_t i, std::size_t j) {
      return std::vector<double>(v.begin() + static_cast<long>(i),
                                 v.begin() + static_cast<long>(j) + 1);
    };
    const std::vector<double> t = slice(in.time_s, c.first, c.last);
    const std::array<bool, 2> unloads{c.first > 0, c.last + 1 < in.time_s.size()};
    fx_.emplace(t, slice(p.fx_n, c.first, c.last), filter, unloads);
    fy_.emplace(t, slice(p.fy_n, c.first, c.last), filter, unloads);
    std::size_t i = c.first, j = c.last;
    while (i < j && p.fy_n[i] <= kCopN) ++i;
    while (j > i && p.fy_n[j] <= kCopN) --j;
    px_.emplace(slice(in.time_s, i, j), slice(p.cop_x_m, i, j), filter);
    py_.emplace(slice(in.time_s, i, j), slice(p.cop_y_m, i, j), filter);
  }
  // Within the clock's tolerance of the onset or release: Sydney S4-AMGait03's plate_3 starts
  // 9.5e-10 s after the stride's first sample, which was otherwise solved without it.
  bool loaded_at(double t) const {
    return t >= start_ - kPlateClockToleranceS && t <= end_ + kPlateClockToleranceS;
  }
  double start() const { return start_; }
  double end() const { return end_; }
  double fx(double t) const { return fx_->at(t); }
  double fy(double t) const { return fy_->at(t); }
  Vec2 cop(double t) const { return {px_->at(t), py_->at(t)}; }

 private:
  static constexpr double kCopN = 50;
  double start_, end_;
  std::optional<StretchSignal> fx_, fy_, px_, py_;
};

// The foot's stance (stride clock) around t by the kinematics' events, if t lies in one: the
// right from its heel strike at 0 (or the next, at the stride's end) to its toe-off, the left
// from its heel strike to its toe-off in the next stride (or the one before, at the start).
std::optional<std::pair<double, double>> stance_around(const GaitEvents& e, Side side, double t) {
  const double T = e.stride_time_s;
  if (side == Side::kRight) {
    if (t <= e.toe_off_r_s) return std::pair{0.0, e.toe_off_r_s};
    if (t >= T) return std::pair{T, T + e.toe_off_r_s};
  } else {
    if (t <= e.toe_off_l_s) return std::pair{e.heel_strike_l_s - T, e.toe_off_l_s};
    if (t >= e.heel_strike_l_s) return std::pair{e.heel_strike_l_s, T + e.toe_off_l_s};
  }
  return std::nullopt;
}

// Whether the foot's plate measures it unloaded at t: the foot is in its stance by the
// kinematics' events, and one of its contacts lies within that same stance, but the plate carries
// under kLoadedBw at t (the event a few frames before the plate's onset, or after its release).
// The foot then carries the plate's reading, which is next to nothing, not the load the support
// model would hand it: solved from the kinematics there, the stride's first sample jumped to the
// second at up to 2.3 times the labs' moment rate (gait-pig, docs/stride_edges.md).
const ContactSignal* measured_unloaded(const std::vector<ContactSignal>& contacts,
                                       const GaitEvents& e, Side side, double t, double t0) {
  const auto stance = stance_around(e, side, t);
  if (!stance) return nullptr;
  for (const ContactSignal& c : contacts)
    if (c.start() - t0 < stance->second && c.end() - t0 > stance->first) return &c;
  return nullptr;
}

// A foot measured unloaded only where the other foot's load is measured too: then the plates
// give the whole floor's reaction. Beside a foot solved from the kinematics the sample stays
// unmeasured: there the support model's handover of the load is the better guess of the two
// (on Winter's sample pair, whose detected heel strike comes 0.04 s before his plate's, the
// right foot unloaded left its unplated left foot with the whole weight: left knee 1.9 times
// the labs' rate at the first sample, against 0.7 with the handover).
void keep_unloaded_only_beside_a_plate(MeasuredFeet& feet,
                                       const std::array<std::vector<bool>, 2>& unloaded) {
  for (int k = 0; k < 2; ++k) {
    if (!feet.foot[k]) continue;
    MeasuredFoot& f = *feet.foot[k];
    const auto& other = feet.foot[1 - k];
    for (std::size_t i = 0; i < f.fy_n.size(); ++i)
      if (unloaded[k][i] && !(other && std::isfinite(other->fy_n[i])))
        for (auto* v : {&f.fx_n, &f.fy_n, &f.cop_rel_ankle_x_m, &f.cop_rel_ankle_y_m})
          (*v)[i] = NAN;
  }
}

// One foot's force and CoP relative to the model's ankle, summed over its contacts, on the
// stride's clock; unloaded (below kLoadedBw) samples are NaN, except those measured_unloaded
// (zero force at the contact's nearest CoP, held: a reading of no load that interpolates
// towards the loaded samples beside it).
MeasuredFoot foot_series(const PlateGrfInput& in, const std::vector<Contact>& mine,
                         const GaitKinematics& kin, const Body& body, Side side, double t0,
                         const PlateFilter& filter, int grid, std::vector<bool>& unloaded) {
  const double stride = kin.events().stride_time_s;
  std::vector<ContactSignal> contacts;
  for (const Contact& c : mine) contacts.emplace_back(in, c, filter);
  MeasuredFoot g;
  const double loaded_n = kLoadedBw * body.mass_kg * kGravity;
  for (int k = 0; k <= grid; ++k) {
    const double t = stride * k / grid;
    std::array<double, 4> sum{};  // fx, fy, fy px, fy py
    for (const ContactSignal& c : contacts) {
      if (!c.loaded_at(t0 + t)) continue;
      const double fy_c = c.fy(t0 + t);
      const Vec2 cop = c.cop(t0 + t);
      sum[0] += c.fx(t0 + t), sum[1] += fy_c, sum[2] += fy_c * cop.x(), sum[3] += fy_c * cop.y();
    }
    const double fy = sum[1];
    g.time_s.push_back(t);
    const Vec2 ankle = foot_positions(body, kin.at(t), side).ankle_m;
    if (!(fy > loaded_n)) {
      const ContactSignal* c = measured_unloaded(contacts, kin.events(), side, t, t0);
      const bool some = c && fy > 0;  // within a contact, under kLoadedBw: the plate's reading
      const Vec2 cop = some ? Vec2(sum[2] / fy, sum[3] / fy) - ankle
                       : c  ? Vec2(c->cop(t0 + t) - ankle)
                            : Vec2(NAN, NAN);
      unloaded[static_cast<std::size_t>(k)] = c != nullptr;
      g.fx_n.push_back(some ? sum[0] : c ? 0.0 : NAN);
      g.fy_n.push_back(some ? fy : c ? 0.0 : NAN);
      g.cop_rel_ankle_x_m.push_back(cop.x());
      g.cop_rel_ankle_y_m.push_back(cop.y());
      continue;
    }
    g.fx_n.push_back(sum[0]);
    g.fy_n.push_back(fy);
    g.cop_rel_ankle_x_m.push_back(sum[2] / fy - ankle.x());
    g.cop_rel_ankle_y_m.push_back(sum[3] / fy - ankle.y());
  }
  return g;
}

// A plate loaded (> kPlateLoadedN) in every frame of a file that spans the stride carries no one
// foot's stance, which ends within every stride: its zero is off, its channels are not in N (a
// raw amplifier output labelled mV read as N does this), or both feet are on it. Refused for a
// plate mapped to a foot, naming its least vertical force, rather than put under the nearest foot
// (which gave an analysis with the whole stride in stance on such files).
void check_unloads(const PlateGrfInput& in, const Contact& c, const PlateAssignment& a, double t0,
                   double t1) {
  const bool spans = in.time_s.front() <= t0 && in.time_s.back() >= t1;
  if (!a.foot || !spans || c.first != 0 || c.last + 1 != in.time_s.size()) return;
  const auto& fy = in.plates[c.plate].fy_n;
  const RequestError e(
      "plate_never_unloaded", a.decided_by == "given" ? "grf.plate_to_foot" : in.field,
      "plate '" + a.plate + "' carries at least " + fmt(*std::min_element(fy.begin(), fy.end())) +
          " N in every frame of the file (" + fmt(in.time_s.front()) + " to " +
          fmt(in.time_s.back()) +
          " s), so no one foot's stance is on it: its zero offset is not removed (a C3D trial's "
          "plate is zeroed on the frames its markers put no foot over it in; this one has too "
          "few, so a foot is over it throughout or the feet are not known) or its channels are "
          "not calibrated to N (check ANALOG:SCALE, OFFSET and UNITS), or it is under both feet "
          "(a treadmill's single plate, which cannot be split between them); map it to none in "
          "grf.plate_to_foot to leave it out",
      ErrorKind::kUnprocessable);
  if (a.decided_by != "given") throw ImplausiblePlates({a.plate}, e);
  throw e;
}

// Which plates a foot's series came from, whether the mapping put them there, and so the field a
// finding about them names: the mapping's, or the file's.
void name_origin(MeasuredFoot& foot, Side side, const std::vector<PlateAssignment>& contacts,
                 const std::string& file_field) {
  std::string plates;
  bool given = false;
  for (const auto& c : contacts)
    if (c.foot == side && plates.find("'" + c.plate + "'") == std::string::npos) {
      plates += (plates.empty() ? "plate '" : ", '") + c.plate + "'";
      given = given || c.decided_by == "given";
      foot.nearest_plates.push_back(c.plate);
    }
  if (given) foot.nearest_plates.clear();
  foot.origin =
      plates + " (" + side_name(side) + " foot, " + (given ? "given" : "nearest foot") + ")";
  foot.fx_field = foot.fy_field = foot.cop_field = given ? "grf.plate_to_foot" : file_field;
  foot.refusal_hint =
      ". For a force-plate file: are px and py in metres, in the kinematics' lab frame, and is "
      "the plate under this foot?";
}

// The plates' clock against the stride's: no overlap is an error, a partial one a warning.
void check_overlap(const PlateGrfInput& in, double t0, double t1, std::vector<Warning>& warnings) {
  if (in.time_s.back() < t0 || in.time_s.front() > t1)
    throw RequestError("grf_outside_stride", in.field,
                       "the file's times (" + fmt(in.time_s.front()) + " to " +
                           fmt(in.time_s.back()) + " s) do not overlap the analysed stride (" +
                           fmt(t0) + " to " + fmt(t1) +
                           " s in the kinematics' time): both files must share one clock",
                       ErrorKind::kUnprocessable);
  if (in.time_s.front() > t0 + 1e-6 || in.time_s.back() < t1 - 1e-6)
    warnings.push_back({"grf_partial",
                        "the force-plate file covers " + fmt(in.time_s.front()) + " to " +
                            fmt(in.time_s.back()) + " s, not the whole analysed stride (" +
                            fmt(t0) + " to " + fmt(t1) +
                            " s): outside it the feet are solved from the kinematics",
                        in.field});
}

}  // namespace

FeetFromPlates grf_from_plates(const PlateGrfInput& in, const GaitKinematics& kin, const Body& body,
                               double stride_start_s, const PlateFilter& filter) {
  check_mapping(in);
  if (!kin.at(0).has_hip)
    throw RequestError("grf_needs_hip_path", in.field,
                       "a force-plate file is in lab coordinates, so the kinematics must say where "
                       "the subject is in the lab: give the hip path (pelvis_tx and pelvis_ty in "
                       "a .mot, hip_x_m and hip_y_m in a CSV, or hip_position_m)",
                       ErrorKind::kUnprocessable);
  const double stride = kin.events().stride_time_s;
  const double t0 = stride_start_s, t1 = stride_start_s + stride;
  FeetFromPlates out;
  check_overlap(in, t0, t1, out.warnings);
  const auto contacts = contacts_in(in, t0, t1);
  std::array<std::vector<Contact>, 2> per_foot;
  for (const Contact& c : contacts) {
    out.contacts.push_back(assign(in, c, kin, body, t0));
    check_unloads(in, c, out.contacts.back(), t0, t1);
  }
  leave_out_far_contacts(in, out.contacts, body, out.warnings);
  leave_out_contacts_in_swing(in, contacts, out.contacts, kin.events(), t0, out.warnings);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Contact& c = contacts[k];
    const PlateAssignment& a = out.contacts[k];
    auto named = foot_in_name(a.plate);
    if (named && in.names_mirrored) named = other(*named);
    if (named && a.foot && *named != *a.foot && a.decided_by == "nearest_foot")
      out.warnings.push_back({"plate_name_disagrees",
                              "plate '" + a.plate + "' is named for the " + side_name(*named) +
                                  " foot, but its centre of pressure from " + fmt(a.start_s) +
                                  " to " + fmt(a.end_s) + " s lies nearest the " +
                                  side_name(*a.foot) +
                                  " foot: map it in grf.plate_to_foot if the name is right",
                              "grf.plate_to_foot"});
    if (a.foot) per_foot[static_cast<int>(*a.foot)].push_back(c);
  }
  if (contacts.empty())
    out.warnings.push_back({"grf_no_contact",
                            "no plate carries more than 20 N within the analysed stride: the "
                            "feet are solved from the kinematics alone",
                            in.field});
  std::size_t in_stride = 0;
  for (double t : in.time_s) in_stride += t >= t0 && t <= t1;
  const int grid = std::clamp(static_cast<int>(in_stride), kMinGrid, kMaxGrid);
  std::array<std::vector<bool>, 2> unloaded;
  for (Side side : {Side::kRight, Side::kLeft}) {
    const auto& mine = per_foot[static_cast<int>(side)];
    unloaded[static_cast<int>(side)].assign(static_cast<std::size_t>(grid) + 1, false);
    if (mine.empty()) continue;
    MeasuredFoot foot =
        foot_series(in, mine, kin, body, side, t0, filter, grid, unloaded[static_cast<int>(side)]);
    name_origin(foot, side, out.contacts, in.field);
    out.feet.foot[static_cast<int>(side)] = std::move(foot);
  }
  keep_unloaded_only_beside_a_plate(out.feet, unloaded);
  return out;
}

std::optional<Warning> pelvis_origin_warning(const KinematicsInput& kinematics,
                                             const std::optional<HipCentrePlacement>& hips) {
  if (kinematics.convention_used.empty() || kinematics.hip_x_m.empty()) return std::nullopt;
  if (hips && hips->source == "osim") return std::nullopt;
  if (!hips)
    return Warning{"hip_from_pelvis_origin",
                   "the force plates' centres of pressure were placed relative to ankles hung from "
                   "the .mot's pelvis_tx/pelvis_ty, taken as the hip joint centre",
                   "grf.text"};
  char offset[96];
  std::snprintf(offset, sizeof offset, "(%.3f, %.3f) m", hips->right_m.x(), hips->right_m.y());
  return Warning{"hip_from_pelvis_origin",
                 "the .mot's pelvis_tx/pelvis_ty is OpenSim's pelvis origin, not the hip joint "
                 "centre: the centres the plates' centres of pressure are placed against were put "
                 "at the " +
                     hips->source.substr(0, hips->source.find('_')) +
                     " family's generic hip offset scaled by the stated height, " + offset +
                     " in the pelvis frame, not at the lab's own; send the lab's scaled model "
                     "(model: {format: osim, text}) for its own hip centre and segments",
                 "grf.text"};
}

}  // namespace og::api
