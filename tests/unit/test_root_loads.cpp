// A measured root foot's plate and the residual at the hips on the chain (core/root_loads): two
// formulations of the same mechanics agree. The Lagrange chain, with those loads on it, needs at
// the root leg's knee and ankle exactly the moments Newton-Euler gives bottom-up from the plate,
// and foot7's ground pivot carries nothing; the residual moment was fixed at the hip alone, and
// its force by the whole body's balance, so the knee, the ankle and the pivot are the check.
#include <gtest/gtest.h>

#include <cmath>

#include "core/inverse_dynamics.hpp"
#include "core/joints.hpp"
#include "validation/force_plate_sets.hpp"

namespace {

using namespace og;

std::function<MeasuredGrf(double)> plates(const api::ForcePlateSet& set) {
  return [&set](double t) {
    MeasuredGrf m;
    const auto& time = set.angles.time_s;
    const auto k = static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t - 1e-12) -
                                            time.begin());
    for (int side = 0; side < 2; ++side)
      if (!set.fx_n[side].empty() && k < time.size() && !set.cop_rel_ankle_x_m[side].empty())
        m[side] =
            plate_reading(Vec2(set.fx_n[side][k], set.fy_n[side][k]),
                          Vec2(set.cop_rel_ankle_x_m[side][k], set.cop_rel_ankle_y_m[side][k]));
    return m;
  };
}

TEST(RootLoads, TheChainWithThePlateAndTheResidualIsTheBottomUpLeg) {
  int checked = 0;
  for (const auto& set : api::force_plate_sets()) {
    if (set.cop_rel_ankle_x_m[0].empty() && set.cop_rel_ankle_x_m[1].empty()) continue;
    const GaitKinematics kin(set.angles, set.events, 6.0);
    std::vector<double> times(set.angles.time_s.begin(), set.angles.time_s.end() - 1);
    InverseDynamicsOptions opt;
    opt.measured = plates(set);
    for (Preset preset : {Preset::kFoot7, Preset::kPaper6}) {
      const Model model = make_model(set.body, preset);
      const auto id = inverse_dynamics(model, kin, times, opt);
      ChainEvaluation e;
      for (const auto& s : id) {
        if (!s.root_loads.root_measured || s.phase != PhaseKind::kSingleSupport) continue;
        evaluate_chain(model, kin.at(s.time_s), s.root, e);
        const Chain& chain = *e.chain;
        const VecN M = moments_from_generalised(e.s.B * e.qdd - e.s.c) -
                       root_load_torques(chain, e.s, s.root_loads);
        std::array<double, kJointCount> clinical{};
        clinical_moments(chain, M, [&](int j) -> double& { return clinical[j]; });
        for (JointKind joint : {JointKind::kAnkle, JointKind::kKnee}) {
          if (chain.link_of(joint, s.root) < 0) continue;
          const int j = joint_index(joint, s.root);
          EXPECT_NEAR(clinical[j], s.moment_nm[j], 1e-6 * set.body.mass_kg)
              << set.name << " t " << s.time_s << " joint " << j << " preset "
              << static_cast<int>(preset);
        }
        if (preset == Preset::kFoot7) {
          EXPECT_NEAR(M[0], 0.0, 1e-6 * set.body.mass_kg) << set.name << " t " << s.time_s;
        }
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 50);
}

}  // namespace
