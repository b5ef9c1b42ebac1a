#include "names.hpp"

#include <array>
#include <utility>

namespace og::api {

std::string preset_name(Preset p) { return p == Preset::kPaper6 ? "paper6" : "foot7"; }

std::optional<Preset> parse_preset(const std::string& s) {
  if (s == "paper6") return Preset::kPaper6;
  if (s == "foot7") return Preset::kFoot7;
  return std::nullopt;
}

namespace {

template <class E, std::size_t N>
std::optional<E> lookup(const std::array<std::pair<E, const char*>, N>& table,
                        const std::string& s) {
  for (const auto& [e, name] : table)
    if (s == name) return e;
  return std::nullopt;
}

template <class E, std::size_t N>
std::string name_of(const std::array<std::pair<E, const char*>, N>& table, E e) {
  for (const auto& [v, name] : table)
    if (v == e) return name;
  return "?";
}

constexpr std::array<std::pair<DoubleSupportSplit, const char*>, 4> kSplits{
    {{DoubleSupportSplit::kMinEffort, "min_effort"},
     {DoubleSupportSplit::kSmoothTransition, "smooth_transition"},
     {DoubleSupportSplit::kFootContact, "foot_contact"},
     {DoubleSupportSplit::kLinearHandover, "linear_handover"}}};
constexpr std::array<std::pair<FitMethod, const char*>, 4> kFitMethods{
    {{FitMethod::kNone, "none"},
     {FitMethod::kLocal, "local"},
     {FitMethod::kGa, "ga"},
     {FitMethod::kHybrid, "hybrid"}}};
constexpr std::array<std::pair<GlobalAlgorithm, const char*>, 4> kGlobals{
    {{GlobalAlgorithm::kCrs2Lm, "crs2_lm"},
     {GlobalAlgorithm::kEsch, "esch"},
     {GlobalAlgorithm::kIsres, "isres"},
     {GlobalAlgorithm::kCmaes, "cmaes"}}};
constexpr std::array<std::pair<LocalAlgorithm, const char*>, 3> kLocals{
    {{LocalAlgorithm::kBobyqa, "bobyqa"},
     {LocalAlgorithm::kSlsqp, "slsqp"},
     {LocalAlgorithm::kGaussNewton, "gauss_newton"}}};

// The one-sided engagements by the motion they resist: at the ankle dorsiflexion and
// plantarflexion, at the knee and hip flexion and extension.
constexpr std::array<std::pair<Engagement, const char*>, 3> kAnkleEngagements{
    {{Engagement::kBilateral, "bilateral"},
     {Engagement::kPositiveOnly, "dorsiflexion"},
     {Engagement::kNegativeOnly, "plantarflexion"}}};
constexpr std::array<std::pair<Engagement, const char*>, 3> kKneeHipEngagements{
    {{Engagement::kBilateral, "bilateral"},
     {Engagement::kPositiveOnly, "flexion"},
     {Engagement::kNegativeOnly, "extension"}}};
constexpr std::array<std::pair<Verdict, const char*>, 6> kVerdicts{
    {{Verdict::kIdentifiable, "identifiable"},
     {Verdict::kNoBenefit, "no_benefit"},
     {Verdict::kAtBound, "at_bound"},
     {Verdict::kMechanicalStop, "mechanical_stop"},
     {Verdict::kFlatOptimum, "flat_optimum"},
     {Verdict::kUncertainMoments, "uncertain_moments"}}};
constexpr std::array<std::pair<EventsSource, const char*>, 4> kEventsSources{
    {{EventsSource::kGiven, "given"},
     {EventsSource::kDetected, "detected"},
     {EventsSource::kFile, "file"},
     {EventsSource::kDefaultGait, "default_gait"}}};
constexpr std::array<std::pair<Processing, const char*>, 3> kProcessings{
    {{Processing::kDefault, "default"},
     {Processing::kPlugInGait, "plug_in_gait"},
     {Processing::kAuto, "auto"}}};
constexpr std::array<std::pair<JointKind, const char*>, 3> kOrthosisJoints{
    {{JointKind::kAnkle, "ankle"}, {JointKind::kKnee, "knee"}, {JointKind::kHip, "hip"}}};
constexpr std::array<std::pair<ElementSide, const char*>, 3> kSides{
    {{ElementSide::kBoth, "both"}, {ElementSide::kLeft, "left"}, {ElementSide::kRight, "right"}}};

}  // namespace

std::string engagement_name(Engagement e, JointKind joint) {
  return joint == JointKind::kAnkle ? name_of(kAnkleEngagements, e)
                                    : name_of(kKneeHipEngagements, e);
}
std::optional<Engagement> parse_engagement(const std::string& s, JointKind joint) {
  return joint == JointKind::kAnkle ? lookup(kAnkleEngagements, s) : lookup(kKneeHipEngagements, s);
}
std::string element_joint_name(JointKind j) { return name_of(kOrthosisJoints, j); }
std::optional<JointKind> parse_element_joint(const std::string& s) {
  return lookup(kOrthosisJoints, s);
}
std::string element_side_name(ElementSide s) { return name_of(kSides, s); }
std::optional<ElementSide> parse_element_side(const std::string& s) { return lookup(kSides, s); }

std::string verdict_code(Verdict v) { return name_of(kVerdicts, v); }
std::string events_source_name(EventsSource s) { return name_of(kEventsSources, s); }

std::string processing_name(Processing p) { return name_of(kProcessings, p); }
std::optional<Processing> parse_processing(const std::string& s) { return lookup(kProcessings, s); }
std::string split_name(DoubleSupportSplit s) { return name_of(kSplits, s); }
std::optional<DoubleSupportSplit> parse_split(const std::string& s) { return lookup(kSplits, s); }
std::string fit_method_name(FitMethod m) { return name_of(kFitMethods, m); }
std::optional<FitMethod> parse_fit_method(const std::string& s) { return lookup(kFitMethods, s); }
std::string global_name(GlobalAlgorithm g) { return name_of(kGlobals, g); }
std::optional<GlobalAlgorithm> parse_global(const std::string& s) { return lookup(kGlobals, s); }
std::string local_name(LocalAlgorithm l) { return name_of(kLocals, l); }
std::optional<LocalAlgorithm> parse_local(const std::string& s) { return lookup(kLocals, s); }

const std::vector<std::string>& angle_names(AngleFormat format) {
  static const std::vector<std::string> segments(kSegmentNames.begin(), kSegmentNames.end());
  static const std::vector<std::string> joints = {"trunk", "hip_r",  "knee_r", "ankle_r",
                                                  "hip_l", "knee_l", "ankle_l"};
  return format == AngleFormat::kSegmentAngles ? segments : joints;
}

}  // namespace og::api
