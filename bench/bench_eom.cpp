// The chain's equations of motion and the inverse dynamics of one cycle, per call, both presets;
// JSON on stdout (median over repeated batches). The cycle is timed in its two passes: sampling
// the filtered kinematics at the 101 times (kinematics_cycle_us) and the dynamics from those
// samples (inverse_dynamics_cycle_us); inverse_dynamics_with_sampling_cycle_us is both in one
// call, as inverse_dynamics(model, kin, times, options) runs them.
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
