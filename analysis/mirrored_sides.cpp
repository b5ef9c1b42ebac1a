#include "mirrored_sides.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace og::api {
namespace {

// "thigh_r" <-> "thigh_l"; other names as they are.
std::string other_side_name(const std::string& name) {
  std::string n = name;
  if (n.size() > 2 && n[n.size() - 2] == '_' && (n.back() == 'r' || n.back() == 'l'))
    n.back() = n.back() == 'r' ? 'l' : 'r';
  return n;
}

template <class V>
std::map<std::string, V> keys_swapped(const std::map<std::string, V>& m) {
  std::map<std::string, V> out;
  for (const auto& [k, v] : m) out[other_side_name(k)] = v;
  return out;
}

std::optional<Side> other(const std::optional<Side>& s) {
  if (!s) return s;
  return og::other(*s);
}

ElementSide other(ElementSide s) {
  return s == ElementSide::kRight  ? ElementSide::kLeft
         : s == ElementSide::kLeft ? ElementSide::kRight
                                   : s;
}

// Segments and joints: [right..., left...] after the trunk (kSegmentNames), or the six joints
// (kJointNames): the side's block swapped with the other's.
template <class A>
void swap_segments(A& a) {
  std::swap(a[kThighR], a[kThighL]), std::swap(a[kShankR], a[kShankL]);
  std::swap(a[kFootR], a[kFootL]);
}
template <class A>
void swap_joints(A& a) {
  for (int j = 0; j < kJointCount / 2; ++j) std::swap(a[j], a[j + kJointCount / 2]);
}

Eigen::Vector3d across(const Eigen::Vector3d& v) { return {v.x(), v.y(), -v.z()}; }

// The mirror image of a pelvis pose: z, list and rotation turn over; tilt and x, y stay.
PelvisPose mirrored(PelvisPose p) {
  for (auto* v : {&p.tz_m, &p.list_deg, &p.rotation_deg})
    for (double& x : *v) x = -x;
  return p;
}

void mirror(SagittalCentres& c) { std::swap(c.legs[0], c.legs[1]); }

void mirror(KinematicsInput& k) {
  k.angles_deg = keys_swapped(k.angles_deg);
  k.marker_lengths_m = keys_swapped(k.marker_lengths_m);
  if (!k.hip_l_x_m.empty()) {  // absent, the right hip's path stands for both
    std::swap(k.hip_x_m, k.hip_l_x_m);
    std::swap(k.hip_y_m, k.hip_l_y_m);
  }
  if (k.pelvis) k.pelvis = mirrored(*k.pelvis);
  if (k.sagittal_centres) mirror(*k.sagittal_centres);
  if (k.lab) {
    for (auto* m : {&k.lab->moment_nm_per_kg, &k.lab->angle_deg, &k.lab->flexion_axis_tilt_deg,
                    &k.lab->moment_about_lateral_axis_nm_per_kg})
      *m = keys_swapped(*m);
    std::map<std::string, std::string> points;  // "moment.ankle_r" -> its point's label
    for (const auto& [key, label] : k.lab->points) {
      const auto dot = key.find('.');
      points[key.substr(0, dot + 1) + other_side_name(key.substr(dot + 1))] = label;
    }
    k.lab->points = std::move(points);
  }
  if (k.file_events) {
    std::swap(k.file_events->heel_strike_s[0], k.file_events->heel_strike_s[1]);
    std::swap(k.file_events->toe_off_s[0], k.file_events->toe_off_s[1]);
  }
  k.stride_side = other(k.stride_side);
}

void mirror(StiffnessOptions& o) { o.element.side = other(o.element.side); }

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Where a quotation opened at i ('name', a file's own label) closes; npos if it is an apostrophe
// (the left's) or never closes.
std::size_t quotation_end(const std::string& text, std::size_t i) {
  if (text[i] != '\'' || (i > 0 && is_word_char(text[i - 1]))) return std::string::npos;
  for (std::size_t j = i + 1; j < text.size(); ++j)
    if (text[j] == '\'' && (j + 1 == text.size() || !is_word_char(text[j + 1]))) return j;
  return std::string::npos;
}

constexpr std::pair<const char*, const char*> kSideWords[] = {
    {"right", "left"}, {"Right", "Left"}, {"RIGHT", "LEFT"}, {"R", "L"}};

// A word that names a side, as the other side's.
std::string other_side_word(const std::string& word) {
  for (const auto& [a, b] : kSideWords)
    if (word == a || word == b) return word == a ? b : a;
  return other_side_name(word);
}

// The length of the longest of `kept` that stands whole at text[i] (no word character joined on
// either side); 0 if none does.
std::size_t kept_name_at(const std::string& text, std::size_t i,
                         const std::vector<std::string>& kept) {
  if (i > 0 && is_word_char(text[i - 1])) return 0;
  std::size_t longest = 0;
  for (const std::string& name : kept) {
    const std::size_t end = i + name.size();
    if (name.size() > longest && text.compare(i, name.size(), name) == 0 &&
        (end == text.size() || !is_word_char(text[end])))
      longest = name.size();
  }
  return longest;
}

// A word the analysis writes itself about a side: right, R, ankle_r, thigh_l, ...
bool analysis_word(const std::string& name) {
  const auto is = [&](const char* w) { return name == w; };
  return std::ranges::any_of(kSideWords,
                             [&](const auto& w) { return is(w.first) || is(w.second); }) ||
         std::ranges::any_of(kJointNames, is) || std::ranges::any_of(kSegmentNames, is);
}

}  // namespace

AnalysisRequest mirrored(const AnalysisRequest& request) {
  AnalysisRequest m = request;
  if (m.kinematics) mirror(*m.kinematics);
  std::swap(m.grf[0], m.grf[1]);
  if (m.grf_plates) {
    for (auto& [plate, foot] : m.grf_plates->plate_to_foot) foot = other(foot);
    m.grf_plates->names_mirrored = !m.grf_plates->names_mirrored;
  }
  if (m.lab_model) {
    const Eigen::Vector3d r = m.lab_model->hip_r_in_pelvis_m;
    m.lab_model->hip_r_in_pelvis_m = across(m.lab_model->hip_l_in_pelvis_m);
    m.lab_model->hip_l_in_pelvis_m = across(r);
  }
  if (m.static_trial) mirror(*m.static_trial);
  mirror(m.options.stiffness);
  m.options.fit.element.side = other(m.options.fit.element.side);
  return m;
}

std::vector<std::string> own_names(const AnalysisRequest& request) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& name) {
    if (!name.empty() && !analysis_word(name)) names.push_back(name);
  };
  if (const auto& g = request.grf_plates) {
    for (const PlateSeries& p : g->plates) add(p.name);
    for (const auto& [plate, foot] : g->plate_to_foot) add(plate);
  }
  if (const auto& k = request.kinematics) {
    for (const std::string& m : k->landmark_markers) add(m);
    if (k->lab)
      for (const auto& [key, label] : k->lab->points) add(label);
  }
  return names;
}

std::string sides_swapped_in_words(const std::string& text, const std::vector<std::string>& names) {
  std::vector<std::string> kept = names;
  kept.insert(kept.end(), {"left out", "Left out"});  // a verb, no side
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (const std::size_t end = quotation_end(text, i); end != std::string::npos) {
      out += text.substr(i, end + 1 - i);  // a quoted name is the file's own, as it is
      i = end + 1;
    } else if (const std::size_t n = kept_name_at(text, i, kept); n > 0) {
      out += text.substr(i, n);
      i += n;
    } else if (!is_word_char(text[i])) {
      out += text[i++];
    } else {
      std::size_t j = i;
      while (j < text.size() && is_word_char(text[j])) ++j;
      out += other_side_word(text.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

namespace {

Warning swapped(Warning w, const std::vector<std::string>& kept) {
  w.message = sides_swapped_in_words(w.message, kept);
  w.field = sides_swapped_in_words(w.field, kept);
  return w;
}

bool from_inputs(const Warning& w, const AnalysisRequest& original) {
  const auto in = [&](const std::vector<Warning>& list) {
    return std::ranges::any_of(
        list, [&](const Warning& x) { return x.code == w.code && x.message == w.message; });
  };
  return (original.kinematics && in(original.kinematics->warnings)) ||
         (original.grf_plates && in(original.grf_plates->warnings));
}

void mirror_back(FitResult& f) {
  for (FitSample& s : f.samples) {
    swap_joints(s.moment_nm);
    std::swap(s.grf_n[0], s.grf_n[1]);
    swap_segments(s.q_sim), swap_segments(s.qd_sim);
  }
  swap_segments(f.rms_angle_deg_per_segment), swap_segments(f.rms_velocity_deg_s_per_segment);
}

void mirror_back(LabReferenceOut& l) {
  for (auto* m : {&l.moments_nm_per_kg, &l.angles_deg, &l.moments_about_lateral_axis_nm_per_kg})
    *m = keys_swapped(*m);
  for (auto* m :
       {&l.rms_difference_nm_per_kg, &l.angle_rms_difference_deg, &l.flexion_axis_tilt_deg,
        &l.rms_difference_about_lateral_axis_nm_per_kg, &l.frame_to_frame_swing_nm_per_kg})
    *m = keys_swapped(*m);
  l.compared_samples = keys_swapped(l.compared_samples);
  l.compared_samples_about_lateral_axis = keys_swapped(l.compared_samples_about_lateral_axis);
  std::map<std::string, std::string> points;
  for (const auto& [key, label] : l.points) {
    const auto dot = key.find('.');
    points[key.substr(0, dot + 1) + other_side_name(key.substr(dot + 1))] = label;
  }
  l.points = std::move(points);
}

// The events of a stride from the left heel strike, named by the real feet: the model's right
// heel strike (0) is the left's, its left toe-off the right's, and so on.
GaitEvents real_events(const GaitEvents& e) {
  GaitEvents out = e;
  out.heel_strike_r_s = e.heel_strike_l_s, out.heel_strike_l_s = e.heel_strike_r_s;
  out.toe_off_r_s = e.toe_off_l_s, out.toe_off_l_s = e.toe_off_r_s;
  return out;
}

}  // namespace

AnalysisResult mirrored_back(AnalysisResult r, const AnalysisRequest& original) {
  r.events = real_events(r.events);
  r.stride.lead = og::other(r.stride.lead);
  for (PhaseOut& p : r.phases) p.leading = og::other(p.leading);
  swap_joints(r.moments_nm);
  std::swap(r.bottom_up[0], r.bottom_up[1]);
  std::swap(r.foot_never_flat[0], r.foot_never_flat[1]);
  std::swap(r.cop_off_foot_ankle_error_nm_per_kg[0], r.cop_off_foot_ankle_error_nm_per_kg[1]);
  std::swap(r.grf_right, r.grf_left);
  for (PlateAssignment& p : r.plates) p.foot = other(p.foot);
  if (r.lab_reference) mirror_back(*r.lab_reference);
  if (original.kinematics) r.marker_set = original.kinematics->marker_set;
  for (auto& u : r.moment_uncertainty_nm_per_kg) swap_joints(u);
  swap_segments(r.reference_angle_rad);
  std::swap(r.ankle_position_m[0], r.ankle_position_m[1]);
  std::swap(r.sole_y_m[0], r.sole_y_m[1]);
  std::swap(r.body.thigh_scale[0], r.body.thigh_scale[1]);
  std::swap(r.body.shank_scale[0], r.body.shank_scale[1]);
  if (r.hip_centres) {
    const Eigen::Vector3d right = r.hip_centres->right_m;
    r.hip_centres->right_m = across(r.hip_centres->left_m);
    r.hip_centres->left_m = across(right);
  }
  if (r.fit) mirror_back(*r.fit);
  r.fit_options.element.side = other(r.fit_options.element.side);
  for (FitIdentification& f : r.fit_identification)
    f.joint = (f.joint + kJointCount / 2) % kJointCount;
  swap_joints(r.stiffness.j_per_joint_at_opt);
  swap_joints(r.stiffness.j_per_joint_without);
  mirror(r.stiffness_options);
  std::swap(r.quasi_stiffness[0], r.quasi_stiffness[1]);
  for (auto& x : r.refit) swap_joints(x.j_refit_per_joint_nm_s);
  const std::vector<std::string> kept = own_names(original);
  r.verdict_reason = sides_swapped_in_words(r.verdict_reason, kept);
  for (Warning& w : r.warnings)
    if (!from_inputs(w, original)) w = swapped(std::move(w), kept);
  for (Warning& w : r.stride.warnings) w = swapped(std::move(w), kept);
  return r;
}

RequestError mirrored_back(const RequestError& e, const AnalysisRequest& original) {
  const std::vector<std::string> kept = own_names(original);
  return RequestError(e.code, sides_swapped_in_words(e.field, kept),
                      sides_swapped_in_words(e.what(), kept), e.kind);
}

}  // namespace og::api
