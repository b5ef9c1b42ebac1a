#pragma once
// The joint centres the clinical gait models (Plug-in Gait / CGM1, CGM2) place from surface
// markers, in any length unit the caller keeps to (the regressions' constants are in mm and are
// converted with `mm`, the caller's unit per millimetre):
//  - the pelvis frame: origin between the ASIS markers, y towards the left ASIS, x forward (from
//    the mid-PSIS or sacrum towards the mid-ASIS, made perpendicular to y), z = x × y (up);
//  - the hip: Davis et al. (1991) as Plug-in Gait applies it (leg length, ASIS-to-trochanter
//    distance, marker radius), or Harrington et al. (2007) from the pelvis' width (ASIS to ASIS)
//    and depth (mid-ASIS to mid-PSIS);
//  - the knee and the ankle: Plug-in Gait's chord function, the centre in the plane of the
//    proximal centre, the wand (THI, TIB) and the lateral marker (KNE, ANK), at `offset` from the
//    lateral marker (half the joint's width plus the marker's radius), with the proximal centre
//    seen from it at a right angle, on the side of the line proximal–lateral away from the wand.
#include <Eigen/Dense>
#include <optional>

#include "core/gait_cycle.hpp"

namespace og::api {

struct PelvisFrame {
  Eigen::Vector3d origin;
  Eigen::Matrix3d axes;  // columns: x forward, y left, z up
  Eigen::Vector3d to_lab(const Eigen::Vector3d& local) const { return origin + axes * local; }
};

// rear: the mid-PSIS or the sacrum marker.
PelvisFrame pelvis_frame(const Eigen::Vector3d& rasi, const Eigen::Vector3d& lasi,
                         const Eigen::Vector3d& rear);

struct DavisInputs {
  double mean_leg_length = 0;  // both legs' mean: the regression's C
  double asis_trochanter = 0;  // this side's (Plug-in Gait: 0.1288 leg length - 48.56 mm)
  double inter_asis = 0;       // the ASIS markers' distance
  double marker_radius = 0;
};

// The hip centre in the pelvis frame (Davis et al. 1991, Plug-in Gait's form); mm: the caller's
// unit per millimetre (1 for mm, 1e-3 for m).
Eigen::Vector3d davis_hip(const DavisInputs& in, Side side, double mm);

// Plug-in Gait's ASIS-to-trochanter distance from the leg length when the file gives none.
double plug_in_gait_asis_trochanter(double leg_length, double mm);

// The hip centre in the pelvis frame from the pelvis' width and depth (Harrington et al. 2007,
// their regression without leg length).
Eigen::Vector3d harrington_hip(double width, double depth, Side side, double mm);

// Plug-in Gait's chord function (see the header comment); nullopt where the three points are
// (nearly) in line or the offset is not shorter than the proximal centre's distance.
std::optional<Eigen::Vector3d> chord_joint_centre(const Eigen::Vector3d& proximal,
                                                  const Eigen::Vector3d& wand,
                                                  const Eigen::Vector3d& lateral, double offset);

}  // namespace og::api
