#include "legs_off_plates.hpp"

#include <array>
#include <stdexcept>

#include "core/joints.hpp"

namespace og::api {
namespace {

// Per sample, the legs neither inverse dynamics solves from a plate ([right, left]).
std::vector<std::array<bool, 2>> off_plates(const std::vector<InverseDynamicsSample>& lab,
                                            const std::vector<InverseDynamicsSample>& own,
                                            std::size_t samples) {
  if (lab.size() != own.size() || lab.size() != samples)
    throw std::logic_error("legs_off_plates: the two processings' samples differ");
  std::vector<std::array<bool, 2>> off(lab.size());
  for (std::size_t k = 0; k < lab.size(); ++k)
    for (int side = 0; side < 2; ++side)
      off[k][side] = !lab[k].bottom_up[side] && !own[k].bottom_up[side];
  return off;
}

// A leg's three clinical joints in kJointNames order.
std::array<int, 3> leg_joints(int side) {
  const Side s = side == 0 ? Side::kRight : Side::kLeft;
  return {joint_index(JointKind::kAnkle, s), joint_index(JointKind::kKnee, s),
          joint_index(JointKind::kHip, s)};
}

}  // namespace

void own_processing_off_plates(std::vector<InverseDynamicsSample>& lab,
                               const std::vector<InverseDynamicsSample>& own) {
  const auto off = off_plates(lab, own, lab.size());
  for (std::size_t k = 0; k < lab.size(); ++k) {
    InverseDynamicsSample& s = lab[k];
    const InverseDynamicsSample& o = own[k];
    if (off[k][0] && off[k][1]) {
      const auto angles = s.joint_angle_rad;
      s = o;
      s.joint_angle_rad = angles;
      continue;
    }
    for (int side = 0; side < 2; ++side) {
      if (!off[k][side]) continue;
      for (int i : leg_joints(side)) {
        s.moment_nm[i] = o.moment_nm[i];
        s.chain_moment_nm[i] = o.chain_moment_nm[i];
      }
      s.grf_n[side] = o.grf_n[side];
      s.cop_rel_ankle_x_m[side] = o.cop_rel_ankle_x_m[side];
      s.total_grf_n = o.total_grf_n;
    }
  }
}

void own_fit_off_plates(FitResult& lab, const FitResult& own,
                        const std::vector<InverseDynamicsSample>& lab_id,
                        const std::vector<InverseDynamicsSample>& own_id) {
  if (own.samples.size() != lab.samples.size())
    throw std::logic_error("own_fit_off_plates: the two fits' samples differ");
  const auto off = off_plates(lab_id, own_id, lab.samples.size());
  for (std::size_t k = 0; k < lab.samples.size(); ++k) {
    FitSample& s = lab.samples[k];
    const FitSample& o = own.samples[k];
    for (int side = 0; side < 2; ++side) {
      if (!off[k][side]) continue;
      for (int i : leg_joints(side)) s.moment_nm[i] = o.moment_nm[i];
      s.grf_n[side] = o.grf_n[side];
      s.total_grf_n = o.total_grf_n;
    }
  }
  lab.evaluations += own.evaluations;
  lab.wall_time_ms += own.wall_time_ms;
  lab.converged = lab.converged && own.converged;
}

}  // namespace og::api
