#pragma once
// One gait cycle of segment angles, low-pass filtered and differentiated (periodic_lowpass),
// evaluable at any time of the cycle.
#include <array>
#include <vector>

#include "gait_cycle.hpp"
#include "periodic_lowpass.hpp"
#include "vec2.hpp"

namespace og {

struct SegmentAngles {
  std::vector<double> time_s;  // first = right heel strike, last = next one
  std::array<std::vector<double>, kSegmentCount> angle_rad;  // absolute segment angles
  // Optional hip joint centre paths (m, lab frame); empty when unknown. With them the chain's
  // root moves as the data say instead of being pinned to the ground. Without the left one the
  // right one stands for both hips.
  std::vector<double> hip_x_m, hip_y_m;      // right hip
  std::vector<double> hip_l_x_m, hip_l_y_m;  // left hip
};

struct KinematicSample {
  std::array<double, kSegmentCount> q, qd, qdd;  // rad, rad/s, rad/s^2
  bool has_hip = false;
  std::array<Vec2, 2> hip_vel_m_s{Vec2(0, 0), Vec2(0, 0)};  // [right, left], when has_hip
  std::array<Vec2, 2> hip_acc_m_s2{Vec2(0, 0), Vec2(0, 0)};
};

class GaitKinematics {
 public:
  GaitKinematics(const SegmentAngles& angles, const GaitEvents& events, double cutoff_hz);
  KinematicSample at(double t_s) const;
  const GaitEvents& events() const { return events_; }

 private:
  GaitEvents events_;
  std::vector<PeriodicSignal> signals_;
  std::vector<PeriodicSignal> hip_;  // right x, y (then left x, y) when given
};

}  // namespace og
