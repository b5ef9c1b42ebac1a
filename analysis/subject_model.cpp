#include "subject_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <tuple>
#include <utility>

#include "foot_floor_points.hpp"

namespace og::api {
namespace {

std::string cm(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f cm", 100 * m);
  return b;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

// Per-frame distances of one segment's end points, both legs pooled (only_leg < 0) or one leg's
// (0 right, 1 left).
std::vector<double> distances(const SagittalCentres* c, const std::string& segment,
                              int only_leg = -1) {
  std::vector<double> all;
  if (!c) return all;
  for (int side = 0; side < static_cast<int>(c->legs.size()); ++side) {
    if (only_leg >= 0 && side != only_leg) continue;
    const LegCentres& leg = c->legs[side];
    const auto& [a, b] = segment == "thigh"   ? std::tie(leg.hip, leg.knee)
                         : segment == "shank" ? std::tie(leg.knee, leg.ankle)
                                              : std::tie(leg.heel, leg.toe);
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      const double d = (a[i] - b[i]).norm();
      if (std::isfinite(d)) all.push_back(d);
    }
  }
  return all;
}

// Where a measured length may come from, best first.
struct Measured {
  std::optional<double> osim_m;
  std::vector<double> static_frames, walking_frames;
  std::string static_source, walking_source;
};

struct Choice {
  SegmentLengthUsed used;
  std::optional<double> override_m;  // what scale_body takes
};

Choice choose(const std::string& segment, std::optional<double> given, double height_scaled,
              const Measured& m) {
  Choice c;
  c.used.segment = segment;
  c.used.height_scaled_m = height_scaled;
  const auto from_frames = [&](const char* source, const std::vector<double>& frames,
                               const std::string& what) {
    c.used.source = source;
    c.used.detail = "median over the frames of the distance between " + what;
    c.used.length_m = quantile(frames, 0.5);
    c.used.spread_m = quantile(frames, 0.95) - quantile(frames, 0.05);
  };
  if (given) {
    c.used.source = "given";
    c.used.detail = "subject.segment_lengths_m." + segment;
    c.used.length_m = *given;
  } else if (m.osim_m) {
    c.used.source = "osim";
    c.used.detail = "the lab's scaled model: the distance between its joint centres";
    c.used.length_m = *m.osim_m;
  } else if (!m.static_frames.empty()) {
    from_frames("static_trial", m.static_frames, m.static_source);
  } else if (!m.walking_frames.empty()) {
    from_frames("recording", m.walking_frames, m.walking_source);
  } else {
    c.used.source = "height";
    c.used.detail = "Winter's fraction of the stated height";
    c.used.length_m = height_scaled;
    return c;
  }
  c.override_m = c.used.length_m;
  return c;
}

// Each leg's own frames of a segment the recording measured on both legs (from its joint
// centres, walking or static); none where the length came from elsewhere or one leg lacks it.
std::optional<std::array<std::vector<double>, 2>> per_leg(const SegmentLengthUsed& u,
                                                          const SagittalCentres* centres) {
  if (!centres || (u.source != "recording" && u.source != "static_trial")) return std::nullopt;
  std::array<std::vector<double>, 2> legs{distances(centres, u.segment, 0),
                                          distances(centres, u.segment, 1)};
  if (legs[0].empty() || legs[1].empty()) return std::nullopt;
  return legs;
}

// Where the two legs' own medians differ by more than half the spread limit, the pooled spread is
// the two legs, not a sliding marker: said, with both medians (each leg takes its own,
// leg_scales). false: they differ so.
bool check_legs_agree(const SegmentLengthUsed& u, const SagittalCentres* centres,
                      std::vector<Warning>& w) {
  const auto legs = per_leg(u, centres);
  if (!legs) return true;
  const auto& [right, left] = *legs;
  const double r = quantile(right, 0.5), l = quantile(left, 0.5);
  if (std::abs(r - l) <= kLengthSpreadLimitM / 2) return true;
  w.push_back({"legs_differ_in_length",
               "the right " + u.segment + "'s centres lie " + cm(r) + " apart and the left's " +
                   cm(l) + " (medians over the frames, " + cm(std::abs(r - l)) +
                   " apart; each leg's own 5-95 % spread " +
                   cm(quantile(right, 0.95) - quantile(right, 0.05)) + " and " +
                   cm(quantile(left, 0.95) - quantile(left, 0.05)) +
                   "): each leg takes its own length (the pooled median, " + cm(u.length_m) +
                   ", is the one reported), so its knee and ankle lie on its own centres. A "
                   "subject's legs rarely differ so much: check the lab's leg length and knee "
                   "and ankle widths for the longer side",
               "kinematics"});
  return false;
}

// Each leg's own length as a multiple of the pooled median the body carries (Body::thigh_scale,
// shank_scale): its median over its own frames; both 1 where the recording did not measure it.
std::array<double, 2> leg_scales(const SegmentLengthUsed& u, const SagittalCentres* centres) {
  const auto legs = per_leg(u, centres);
  if (!legs) return {1.0, 1.0};
  return {quantile((*legs)[0], 0.5) / u.length_m, quantile((*legs)[1], 0.5) / u.length_m};
}

void check_length(const SegmentLengthUsed& u, bool legs_agree, std::vector<Warning>& w) {
  const std::string field = "subject.segment_lengths_m." + u.segment;
  if (u.spread_m && *u.spread_m > kLengthSpreadLimitM && legs_agree)
    w.push_back({"segment_length_spread",
                 "the " + u.segment + "'s marker distance varies by " + cm(*u.spread_m) +
                     " (5-95 % of the frames) around its median " + cm(u.length_m) +
                     ", more than " + cm(kLengthSpreadLimitM) +
                     ": a marker slides, drops out or is swapped; the median is used",
                 "kinematics"});
  if (u.source == "height" || !u.height_scaled_m) return;
  const double rel = u.length_m / *u.height_scaled_m - 1;
  if (std::abs(rel) > kHeightDisagreementLimit)
    w.push_back({"segment_length_vs_height",
                 "the " + u.segment + " measures " + cm(u.length_m) + " (" + u.source +
                     "), but the stated height gives " + cm(*u.height_scaled_m) + " (" +
                     std::to_string(static_cast<int>(std::round(100 * rel))) + " %, more than " +
                     std::to_string(static_cast<int>(100 * kHeightDisagreementLimit)) +
                     " %): check subject.height_m, or the markers; the measured length is used",
                 u.source == "given" ? field : "subject.height_m"});
}

// The lab's masses, centres of mass and inertias; a thigh or shank whose length was given keeps
// Winter's proportions on that length, with the lab's mass.
Body with_lab_segments(Body b, const LabModel& m, bool lab_thigh, bool lab_shank) {
  b.mass_kg = m.total_mass_kg;
  if (lab_thigh) b.thigh = m.thigh;
  if (lab_shank) b.shank = m.shank;
  b.thigh.mass_kg = m.thigh.mass_kg;
  b.shank.mass_kg = m.shank.mass_kg;
  b.hat.mass_kg = m.hat.mass_kg;
  b.hat.com_m = m.hat.com_m;
  b.hat.inertia_kgm2 = m.hat.inertia_kgm2;
  b.foot.body.mass_kg = m.foot.mass_kg;
  b.foot.body.com_m = m.foot.com_m;
  b.foot.body.inertia_kgm2 = m.foot.inertia_kgm2;
  return b;
}

// The heel and toe floor points: a static trial's, else the walking trial's foot markers
// (foot_floor_points.hpp); Winter's foot shape scaled to the foot's length when the length was
// given, or the markers do not give them (the reason in detail).
FootGeometryUsed foot_geometry(
    const Foot& scaled, bool length_given,
    std::initializer_list<std::pair<const SagittalCentres*, const char*>> sources) {
  FootGeometryUsed g;
  g.heel_m = scaled.heel_m, g.toe_m = scaled.toe_m;
  g.detail = length_given ? "Winter's foot shape scaled to subject.segment_lengths_m.foot"
                          : "Winter's foot shape scaled to the foot's length";
  if (length_given) return g;
  std::string why;
  for (const auto& [centres, source] : sources) {
    if (!centres) continue;
    std::string why_not;
    const auto f = foot_floor_points(*centres, scaled.toe_m.x() - scaled.heel_m.x(), why_not);
    if (!f) {
      why += (why.empty() ? "" : "; ") + std::string(source) + ": " + why_not;
      continue;
    }
    g.source = source;
    g.heel_m = f->heel_m, g.toe_m = f->toe_m;
    g.detail = "the heel" + std::string(f->toe_measured ? " and toe-tip markers" : " marker") +
               " projected to the lab's floor at foot flat (" + std::to_string(f->frames) +
               " samples, both legs), relative to the ankle, in the foot frame (" +
               centres->source + ")" +
               (f->toe_measured ? ""
                                : "; the toe point is Winter's heel-to-toe span ahead of it: the "
                                  "forefoot marker is on a metatarsal head, not the toe's tip");
    return g;
  }
  if (!why.empty()) g.detail += " (" + why + ")";
  return g;
}

// The foot's choice with why its length is the height's, as the static trial and the recording
// say it: each distinct note once (both say the same of one marker set).
Choice with_foot_notes(Choice c, std::initializer_list<const SagittalCentres*> centres) {
  if (c.used.source != "height") return c;
  for (const SagittalCentres* k : centres)
    if (k && !k->foot_note.empty() && c.used.detail.find(k->foot_note) == std::string::npos)
      c.used.detail += " (" + k->foot_note + ")";
  return c;
}

// The segments' masses, centres of mass and inertias, and where they came from: the lab's
// scaled model, Jensen's children's fractions, or Winter's adult fractions of the stated mass.
void choose_masses(const SubjectInput& s, const LabModel* lab, bool osim_thigh, bool osim_shank,
                   SubjectModel& out) {
  out.mass_source = "winter_fractions";
  out.mass_detail = "Winter's adult fractions of subject.mass_kg";
  if (const auto child = s.age_years ? paediatric_mass_fractions(*s.age_years) : std::nullopt;
      child && !lab) {
    out.body = with_mass_fractions(out.body, *child);
    out.mass_source = "jensen_children";
    out.mass_detail = child->source +
                      " (segment masses; centres of mass and radii of gyration are Winter's "
                      "fractions of length)";
  }
  if (lab) {
    out.body = with_lab_segments(out.body, *lab, osim_thigh, osim_shank);
    out.mass_source = "osim";
    out.mass_detail = "the lab's scaled model (" + lab->name +
                      "); the HAT's centre of mass is the model's, not calibrated unless "
                      "options.hat_com_calibration asks";
    const double rel = lab->total_mass_kg / s.mass_kg - 1;
    if (std::abs(rel) > kMassDisagreement)
      out.warnings.push_back({"mass_vs_osim",
                              "the lab's model weighs " + std::to_string(lab->total_mass_kg) +
                                  " kg but subject.mass_kg is " + std::to_string(s.mass_kg) +
                                  " kg: the model's segment masses are used for the dynamics, "
                                  "the stated mass for the N m/kg figures",
                              "subject.mass_kg"});
  }
}

}  // namespace

SubjectModel subject_model(const AnalysisRequest& req) {
  const SubjectInput& s = req.subject;
  const Body height_body = scale_body(s.height_m, s.mass_kg);
  const bool recording_mode = req.options.segment_lengths == SegmentLengthMode::kRecording;
  const SagittalCentres* walking =
      recording_mode && req.kinematics && req.kinematics->sagittal_centres
          ? &*req.kinematics->sagittal_centres
          : nullptr;
  const SagittalCentres* still = recording_mode && req.static_trial ? &*req.static_trial : nullptr;
  const LabModel* lab = req.lab_model && recording_mode ? &*req.lab_model : nullptr;
  const auto measured = [&](const std::string& segment, const double LabModel::*len) {
    Measured m;
    if (lab && len) m.osim_m = lab->*len;
    m.static_frames = distances(still, segment);
    m.walking_frames = distances(walking, segment);
    if (still) m.static_source = "the static trial's " + still->source;
    if (walking) m.walking_source = "the recording's " + walking->source;
    return m;
  };
  SubjectModel out;
  SegmentLengthOverrides o = s.lengths;
  const Choice thigh = choose("thigh", s.lengths.thigh_m, height_body.thigh.length_m,
                              measured("thigh", &LabModel::thigh_length_m));
  const Choice shank = choose("shank", s.lengths.shank_m, height_body.shank.length_m,
                              measured("shank", &LabModel::shank_length_m));
  const Choice foot = with_foot_notes(
      choose("foot", s.lengths.foot_m, height_body.foot.body.length_m, measured("foot", nullptr)),
      {still, walking});
  const Choice hat = choose("hat", s.lengths.hat_m, height_body.hat.length_m, Measured{});
  o.foot_m = foot.override_m;
  o.thigh_m = thigh.override_m;
  o.shank_m = shank.override_m;
  const auto centres_of = [&](const SegmentLengthUsed& u) {
    return u.source == "static_trial" ? still : walking;
  };
  for (const Choice* c : {&thigh, &shank, &foot, &hat}) {
    out.lengths.push_back(c->used);
    const bool legs_agree =
        c == &foot || c == &hat || check_legs_agree(c->used, centres_of(c->used), out.warnings);
    check_length(c->used, legs_agree, out.warnings);
  }
  out.body = scale_body(s.height_m, s.mass_kg, o);
  out.foot_geometry = foot_geometry(out.body.foot, s.lengths.foot_m.has_value(),
                                    {{still, "static_trial"}, {walking, "recording"}});
  if (out.foot_geometry.source != "height") {
    MeasuredGeometry g;
    g.foot_heel_m = out.foot_geometry.heel_m, g.foot_toe_m = out.foot_geometry.toe_m;
    out.body = scale_body(s.height_m, s.mass_kg, o, g);
  }
  choose_masses(s, lab, thigh.used.source == "osim", shank.used.source == "osim", out);
  out.body.thigh_scale = leg_scales(thigh.used, centres_of(thigh.used));
  out.body.shank_scale = leg_scales(shank.used, centres_of(shank.used));
  return out;
}

}  // namespace og::api
