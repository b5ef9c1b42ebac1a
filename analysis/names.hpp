#pragma once
// The request/response names of the model's enums (one place, used by the JSON mapping and the
// reports).
#include <optional>
#include <string>
#include <vector>

#include "core/chain.hpp"
#include "core/inverse_dynamics.hpp"
#include "core/moment_fit.hpp"
#include "core/stiffness.hpp"
#include "types.hpp"

namespace og::api {

std::string preset_name(Preset p);
std::optional<Preset> parse_preset(const std::string& s);
std::string processing_name(Processing p);  // options.processing, model.filtering.processing
std::optional<Processing> parse_processing(const std::string& s);
std::string split_name(DoubleSupportSplit s);
std::optional<DoubleSupportSplit> parse_split(const std::string& s);
std::string fit_method_name(FitMethod m);
std::optional<FitMethod> parse_fit_method(const std::string& s);
std::string global_name(GlobalAlgorithm g);
std::optional<GlobalAlgorithm> parse_global(const std::string& s);
std::string local_name(LocalAlgorithm l);
std::optional<LocalAlgorithm> parse_local(const std::string& s);
// Engagement names depend on the joint: dorsiflexion / plantarflexion at the ankle, flexion /
// extension at the knee and hip.
std::string engagement_name(Engagement e, JointKind joint);
std::optional<Engagement> parse_engagement(const std::string& s, JointKind joint);
std::string element_joint_name(JointKind j);
std::optional<JointKind> parse_element_joint(const std::string& s);
std::string element_side_name(ElementSide s);
std::optional<ElementSide> parse_element_side(const std::string& s);
// The verdict's code in the response (stiffness.identifiable_code).
std::string verdict_code(Verdict v);
// Where the analysed stride's events came from (events.source).
std::string events_source_name(EventsSource s);

// A request's bounds that the command line's flags share: subject.height_m and subject.mass_kg.
struct Bounds {
  double lo, hi;
};
inline constexpr Bounds kHeightBoundsM{0.5, 2.5};
inline constexpr Bounds kMassBoundsKg{10, 300};

// The two names of a two-way option (the first means true): options.hat_com_calibration,
// options.residual_reduction and options.segment_lengths.
struct TwoWayOption {
  const char* on;
  const char* off;
};
inline constexpr TwoWayOption kHatComCalibration{"cop_on_foot", "none"};
inline constexpr TwoWayOption kResidualReduction{"cop_prior", "none"};
inline constexpr TwoWayOption kSegmentLengths{"markers", "rigid"};

// The angle series a kinematics input names, in segment order: the seven segment angles, or the
// trunk with the six joint angles that define the other segments.
const std::vector<std::string>& angle_names(AngleFormat format);

}  // namespace og::api
