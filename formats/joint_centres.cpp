#include "joint_centres.hpp"

#include <cmath>

namespace og::api {

PelvisFrame pelvis_frame(const Eigen::Vector3d& rasi, const Eigen::Vector3d& lasi,
                         const Eigen::Vector3d& rear) {
  PelvisFrame f;
  f.origin = (rasi + lasi) / 2;
  const Eigen::Vector3d y = (lasi - rasi).normalized();
  Eigen::Vector3d x = f.origin - rear;
  x = (x - x.dot(y) * y).normalized();
  f.axes << x, y, x.cross(y);
  return f;
}

Eigen::Vector3d davis_hip(const DavisInputs& in, Side side, double mm) {
  // Davis et al.'s angles: the hip centre lies at distance C from the ASIS, theta 28.4 deg
  // (0.5 rad) in Plug-in Gait, beta 18 deg (0.314 rad), C = 0.115 leg length - 15.3 mm.
  const double theta = 0.5, beta = 0.314;
  const double c = 0.115 * in.mean_leg_length - 15.3 * mm;
  const double depth = in.asis_trochanter + in.marker_radius;
  const double x = c * std::cos(theta) * std::sin(beta) - depth * std::cos(beta);
  const double y = c * std::sin(theta) - in.inter_asis / 2;  // negative: towards the right
  const double z = -c * std::cos(theta) * std::cos(beta) - depth * std::sin(beta);
  return {x, side == Side::kRight ? y : -y, z};
}

double plug_in_gait_asis_trochanter(double leg_length, double mm) {
  return 0.1288 * leg_length - 48.56 * mm;
}

Eigen::Vector3d harrington_hip(double width, double depth, Side side, double mm) {
  const double back = -0.24 * depth - 9.9 * mm, down = -0.30 * width - 10.9 * mm;
  const double lateral = 0.33 * width + 7.3 * mm;
  return {back, side == Side::kRight ? -lateral : lateral, down};
}

std::optional<Eigen::Vector3d> chord_joint_centre(const Eigen::Vector3d& proximal,
                                                  const Eigen::Vector3d& wand,
                                                  const Eigen::Vector3d& lateral, double offset) {
  const Eigen::Vector3d to_proximal = proximal - lateral;
  const double d = to_proximal.norm();
  if (!(d > offset) || !(offset > 0)) return std::nullopt;
  const Eigen::Vector3d u = to_proximal / d;
  Eigen::Vector3d w = wand - lateral;
  w -= w.dot(u) * u;  // the wand's side of the line, in the plane of the three points
  if (!(w.norm() > 1e-6 * d)) return std::nullopt;
  w = -w.normalized();
  // The right angle at the centre: it lies on the circle whose diameter is lateral–proximal.
  const double cos_a = offset / d, sin_a = std::sqrt(1 - cos_a * cos_a);
  return lateral + offset * (cos_a * u + sin_a * w);
}

}  // namespace og::api
