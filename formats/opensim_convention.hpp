#pragma once
// Which OpenSim model family wrote a kinematics .mot/.sto, and so how its coordinates are signed.
// The families differ at the knee: gait2392 (and gait2354, gait10dof18musc) count knee flexion
// negative (knee_angle in -120..10 deg), the Rajagopal family (Rajagopal 2015, Lai-Arnold 2017,
// whose knees carry a second coordinate knee_angle_*_beta, and whose arms have coordinates)
// counts it positive (0..120 deg). Hip flexion, ankle dorsiflexion, pelvis tilt and lumbar
// extension are signed alike in both, and every coordinate is zero in the same upright pose.
#include <optional>
#include <string>
#include <vector>

#include "analysis/types.hpp"

namespace og::api {

enum class OpenSimConvention { kGait2392, kRajagopal };
enum class ConventionSource { kGiven, kHeader, kCoordinateSet, kKneeSign, kDefault };

struct ConventionChoice {
  OpenSimConvention convention = OpenSimConvention::kGait2392;
  ConventionSource source = ConventionSource::kDefault;
  std::string evidence;  // what decided it, in words (a header line, a column, the knee's range)
  std::vector<Warning> warnings;
};

std::optional<OpenSimConvention> parse_convention(const std::string& name);
const char* convention_name(OpenSimConvention c);
const char* convention_source_name(ConventionSource s);

// knee flexion = knee_flexion_sign(c) * knee_angle.
double knee_flexion_sign(OpenSimConvention c);

// One knee coordinate as the file holds it (degrees) and where it is, for the messages.
struct KneeColumn {
  std::string label;  // e.g. knee_angle_r
  int column = 0;     // 1-based
  std::vector<double> deg;
};

// Decides the convention: the request's explicit one, else a header line naming the model, else
// the coordinate set (knee_angle_*_beta or arm coordinates: Rajagopal), else the knees' own
// range. Then checks that the knees flex the decided way somewhere in the file (a walking knee
// flexes some 60 deg in swing): a knee that clearly flexes the other way is a RequestError (422)
// on `field` naming the column; a knee that flexes little either way is a warning.
ConventionChoice decide_convention(std::optional<OpenSimConvention> given,
                                   const std::vector<std::string>& header_lines,
                                   const std::vector<std::string>& coordinates,
                                   const std::vector<KneeColumn>& knees, const std::string& field);

}  // namespace og::api
