// The chain's equations of motion and the inverse dynamics of one cycle, per call, both presets;
// JSON on stdout (median over repeated batches). The cycle is timed in its two passes: sampling
// the filtered kinematics at the 101 times (kinematics_cycle_us) and the dynamics from those
// samples (inverse_dynamics_cycle_us); inverse_dynamics_with_sampling_cycle_us is both in one
// call, as inverse_dynamics(model, kin, times, options) runs them. rk4_step_*_ns: one step of the
// fit's forward simulation (integrate_interval: four stages, each a kinematics pass and the
// dynamics), as ga's windows run it (48 steps of 2.5 ms from one state, root at rest).
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/default_gait.hpp"
#include "bench/timing.hpp"
#include "core/forward_dynamics.hpp"
#include "core/inverse_dynamics.hpp"

using og::bench::ns_per_call;

int main() {
  using namespace og;
  const auto& g = api::default_gait();
  const GaitKinematics kin(g.angles, g.events, 6.0);
  std::vector<double> times;
  for (int k = 0; k < 101; ++k) times.push_back(g.events.stride_time_s * k / 100);
  const KinematicSample ks = kin.at(0.3);
  const std::vector<KinematicSample> samples = kin.sample(times);
  nlohmann::json out = nlohmann::json::object();
  volatile double sink = 0;
  for (Preset preset : {Preset::kPaper6, Preset::kFoot7}) {
    const Model model = make_model(scale_body(1.65, 65.0), preset);
    const Chain& c =
        model.chain(Side::kRight, preset == Preset::kPaper6 ? Pivot::kAnkle : Pivot::kHeel);
    const VecN q = link_values(c, ks.q.data()), qd = link_values(c, ks.qd.data());
    const VecN M = VecN::Constant(c.size(), 10.0);
    ChainState s;
    ForwardStep f;
    const std::string name = preset == Preset::kPaper6 ? "paper6" : "foot7";
    const auto forward_ns = [&](bool constrained) {
      return ns_per_call(15, 20000, [&] {
        forward_accelerations(c, q, qd, M, Vec2(0, 0), nullptr, constrained, Vec2(0, 0), s, f);
        sink = sink + f.qdd[0];
      });
    };
    const auto rk4_step_ns = [&](bool constrained) {
      IntervalSetup in;
      in.chain = &c;
      in.constrained = constrained;
      in.step_s = 0.0025;
      in.steps = 48;
      LinkOffsets none;
      none.fill(Vec2(0, 0));
      in.root_acc.assign(2 * in.steps + 1, Vec2(0, 0));
      in.offsets.assign(2 * in.steps + 1, none);
      in.end_acc.assign(2 * in.steps + 1, Vec2(0, 0));
      const TorqueRamp torque{M, VecN::Zero(c.size())};
      return ns_per_call(15, 200,
                         [&] {
                           integrate_interval(in, q, qd, torque, s,
                                              [&](int, const VecN& qq, const VecN&, double) {
                                                sink = sink + qq[0];
                                                return true;
                                              });
                         }) /
             in.steps;
    };
    out[name] = {
        {"eom_ns", ns_per_call(15, 20000,
                               [&] {
                                 compute_eom(c, q, qd, s);
                                 sink = sink + s.c[0];
                               })},
        {"mass_matrix_ns", ns_per_call(15, 20000,
                                       [&] {
                                         forward_kinematics(c, q, qd, s);
                                         mass_matrix(c, s);
                                         sink = sink + s.B(0, 0);
                                       })},
        {"forward_single_support_ns", forward_ns(false)},
        {"forward_double_support_ns", forward_ns(true)},
        {"rk4_step_single_support_ns", rk4_step_ns(false)},
        {"rk4_step_double_support_ns", rk4_step_ns(true)},
        {"kinematics_cycle_us",
         ns_per_call(15, 200, [&] { sink = sink + kin.sample(times)[50].q[0]; }) / 1000},
        {"inverse_dynamics_cycle_us",
         ns_per_call(15, 200,
                     [&] {
                       sink =
                           sink + inverse_dynamics(model, kin, times, samples, {})[50].moment_nm[0];
                     }) /
             1000},
        {"inverse_dynamics_with_sampling_cycle_us",
         ns_per_call(15, 100, [&] {
           sink = sink + inverse_dynamics(model, kin, times, {})[50].moment_nm[0];
         }) / 1000}};
  }
  std::cout << nlohmann::json(
                   {{"benchmark", "EOM and inverse dynamics, one thread (median of 15 batches)"},
                    {"results", out}})
                   .dump(1)
            << "\n";
}
