#pragma once
// One gait cycle of segment angles, low-pass filtered and differentiated (periodic_lowpass),
// evaluable at any time of the cycle.
#include <array>
#include <utility>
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
  // Optional distances between a thigh's or shank's two markers (m; empty for other segments and
  // when unknown). Skin markers slide (docs/validation.md, right_swing). With them the links
  // stretch as the markers do, relative to their mean, so the model accelerates the segments as
  // the data's marker-based ones do (chain_evaluation.hpp).
  std::array<std::vector<double>, kSegmentCount> marker_length_m;
};

struct KinematicSample {
  std::array<double, kSegmentCount> q, qd, qdd;  // rad, rad/s, rad/s^2
  bool has_hip = false;
  std::array<Vec2, 2> hip_pos_m{Vec2(0, 0), Vec2(0, 0)};    // [right, left], when has_hip
  std::array<Vec2, 2> hip_vel_m_s{Vec2(0, 0), Vec2(0, 0)};  // [right, left], when has_hip
  std::array<Vec2, 2> hip_acc_m_s2{Vec2(0, 0), Vec2(0, 0)};
  Vec2 hat_acc_m_s2{0, 0};  // the point the HAT rides on (HatPath), when has_hip
  // Relative stretch of each segment (marker length / its mean - 1) and its rates; zero: rigid.
  std::array<double, kSegmentCount> stretch{}, stretch_rate_1_s{}, stretch_acc_1_s2{};
  // A correction of the HAT's centre-of-mass acceleration (residual reduction, cop_prior.hpp);
  // zero unless one was estimated. It moves nothing: accelerations only, like the offsets.
  Vec2 hat_correction_m_s2{0, 0};
};

// What the HAT (a midline body) rides on. Its fore-aft path is the right hip's: Winter's trunk
// line, which gives the HAT's angle, runs from the right trochanter to the rib cage. Vertically a
// trochanter also rises and falls with the pelvic list, a frontal-plane tilt the sagittal model
// does not have (Winter's right trochanter is above and below the mean of the two hips: see
// docs/validation.md), so by default the HAT follows the pelvis centre (the hips' mean) there.
enum class HatPath { kPelvisCentreVertical, kRightHip };

class GaitKinematics {
 public:
  // angles: the stride (time_s from 0 to events.stride_time_s), low-passed as one period; or the
  // stride within a window of its recording (time_s from -lead to stride + tail, on the stride's
  // clock), low-passed as one period of the window, so that the filter's wrap lies at the
  // window's ends instead of joining the stride's end to its start. at(t) is on the stride's clock.
  // Throws std::invalid_argument for a marker length on a segment other than a thigh or shank, or
  // one that is not positive.
  GaitKinematics(const SegmentAngles& angles, const GaitEvents& events, double cutoff_hz,
                 HatPath hat = HatPath::kPelvisCentreVertical);
  KinematicSample at(double t_s) const;
  // at() at each time: the kinematic pass a caller runs once and hands to every dynamics pass
  // over the same times (inverse_dynamics), instead of each one filtering again.
  std::vector<KinematicSample> sample(const std::vector<double>& times_s) const;
  const GaitEvents& events() const { return events_; }
  // The same kinematics with a HAT acceleration correction, fore-aft, given at times over the
  // cycle (linear between them, periodic).
  GaitKinematics with_hat_correction(const std::vector<double>& times_s,
                                     const std::vector<double>& ax_m_s2) const;
  // The same with a vertical HAT acceleration correction (vertical_force_deconvolution.hpp),
  // kept beside the fore-aft one (each replaces only its own).
  GaitKinematics with_hat_vertical_correction(const std::vector<double>& times_s,
                                              const std::vector<double>& ay_m_s2) const;

 private:
  GaitEvents events_;
  HatPath hat_;
  double window_start_s_ = 0;  // the first sample's time on the stride's clock (0: the stride)
  // Every filtered series in one bank: the segment angles, the hip paths (right x, y, then left
  // x, y when given), the relative stretches (of stretch_segments_, in that order).
  PeriodicSignalBank bank_;
  int hip_signals_ = 0;
  std::vector<int> stretch_segments_;
  std::vector<double> correction_t_, correction_ax_;  // empty: none
  std::vector<double> vertical_t_, vertical_ay_;      // empty: none
  double periodic_linear(double t_s, const std::vector<double>& x,
                         const std::vector<double>& y) const;
};

}  // namespace og
