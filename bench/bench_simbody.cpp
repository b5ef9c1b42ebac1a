// A peer for the chain's dynamics: the same chain built in Simbody (OpenSim's engine), timed in the
// same run as ours, both presets: mass matrix, inverse dynamics of one state, forward dynamics in
// single support and with the double-support loop closed. JSON on stdout (medians of repeated
// batches, ns per call); exits 1 when Simbody's answers differ from ours (a peer that computed
// something else would be no peer).
//
// Simbody's coordinates are the pins' relative angles u_p = q_p - q_(p-1) (ours are absolute), so
// its mass matrix is T^T B T (T: ones on and below the diagonal), its residual mobility forces are
// our joint torques M_j, and its accelerations the differences of ours. Both evaluate from scratch
// per call: ours the kinematics and dynamics passes, Simbody's a changed state realised again.
#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/default_gait.hpp"
#include "bench/timing.hpp"
#include "core/forward_dynamics.hpp"
#include "core/model.hpp"

namespace {

using namespace og;

SimTK::Vec3 v3(const Vec2& v) { return {v.x(), v.y(), 0}; }

// The chain as Simbody pins about z: each body's frame at its root-side joint, turned by its
// absolute angle, as ours; the held end point as two point-in-plane constraints (x and y).
struct SimbodyChain {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody::Pin> pins;
  std::vector<SimTK::Constraint::PointInPlane> hold;
  std::vector<SimTK::Force::MobilityConstantForce> torques;
  SimTK::State state;

  SimbodyChain(const Chain& c, const Vec2& end_point_m, double torque_nm) {
    SimTK::Force::Gravity(forces, matter, SimTK::Vec3(0, -kGravity, 0));
    SimTK::MobilizedBody parent = matter.Ground();
    Vec2 inboard(0, 0);  // the joint on the parent, in the parent's frame
    for (const Link& L : c.links) {
      const double m = L.body.mass_kg, I = L.body.inertia_kgm2;
      // A lamina: central inertia (I/2, I/2, I), shifted to the body origin.
      const SimTK::Inertia about_origin =
          SimTK::Inertia(I / 2, I / 2, I) + SimTK::Inertia::pointMassAt(v3(L.com_m), m);
      const SimTK::Body::Rigid body(SimTK::MassProperties(m, v3(L.com_m), about_origin));
      pins.emplace_back(parent, SimTK::Transform(v3(inboard)), body, SimTK::Transform());
      torques.emplace_back(forces, pins.back(), 0, torque_nm);
      parent = pins.back();
      inboard = L.next_m;
    }
    for (const auto& [normal, height] : {std::pair{SimTK::UnitVec3(1, 0, 0), end_point_m.x()},
                                         std::pair{SimTK::UnitVec3(0, 1, 0), end_point_m.y()}})
      hold.emplace_back(matter.Ground(), normal, height, pins.back(), v3(c.links.back().next_m));
    state = system.realizeTopology();
  }

  void set(const VecN& q, const VecN& qd) {
    for (int p = 0; p < static_cast<int>(pins.size()); ++p) {
      state.updQ()[p] = q[p] - (p > 0 ? q[p - 1] : 0.0);
      state.updU()[p] = qd[p] - (p > 0 ? qd[p - 1] : 0.0);
    }
  }
  void loop_closed(bool closed) {
    for (auto& h : hold) closed ? h.enable(state) : h.disable(state);
  }
};

double relative_difference(const SimTK::Vector& theirs, const VecN& ours) {
  double diff = 0, scale = 0;
  for (int i = 0; i < ours.size(); ++i) {
    diff = std::max(diff, std::abs(theirs[i] - ours[i]));
    scale = std::max(scale, std::abs(ours[i]));
  }
  return diff / std::max(scale, 1e-300);
}

// Relative angles, rates or accelerations from absolute ones.
VecN relative(const VecN& v) {
  VecN r(v.size());
  for (int p = 0; p < v.size(); ++p) r[p] = v[p] - (p > 0 ? v[p - 1] : 0.0);
  return r;
}

}  // namespace

using og::bench::ns_per_call;

int main() {
  const auto& g = api::default_gait();
  const GaitKinematics kin(g.angles, g.events, 6.0);
  const KinematicSample ks = kin.at(0.3);
  constexpr double kTorque = 10.0;  // every joint, as bench_eom
  constexpr double kTolerance = 1e-9;
  nlohmann::json out = nlohmann::json::object();
  volatile double sink = 0;
  bool same = true;
  for (Preset preset : {Preset::kPaper6, Preset::kFoot7}) {
    const Model model = make_model(scale_body(1.65, 65.0), preset);
    const Chain& c =
        model.chain(Side::kRight, preset == Preset::kPaper6 ? Pivot::kAnkle : Pivot::kHeel);
    const int n = c.size();
    const VecN q = link_values(c, ks.q.data()), qd = link_values(c, ks.qd.data()),
               qdd = link_values(c, ks.qdd.data());
    const VecN M = VecN::Constant(n, kTorque);
    ChainState s;
    compute_eom(c, q, qd, s);
    SimbodyChain sb(c, s.joint_pos[n], kTorque);
    sb.set(q, qd);
    const std::string name = preset == Preset::kPaper6 ? "paper6" : "foot7";
    nlohmann::json agreement;

    // Mass matrix.
    const auto ours_mass = [&] {
      forward_kinematics(c, q, qd, s);
      mass_matrix(c, s);
    };
    SimTK::Matrix Msb;
    const auto theirs_mass = [&] {
      sb.set(q, qd);
      sb.system.realize(sb.state, SimTK::Stage::Position);
      sb.matter.calcM(sb.state, Msb);
    };
    ours_mass();
    theirs_mass();
    {
      MatN T = MatN::Zero(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) T(i, j) = 1;
      const MatN ours_rel = T.transpose() * s.B * T;
      double diff = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) diff = std::max(diff, std::abs(Msb(i, j) - ours_rel(i, j)));
      agreement["mass_matrix"] = diff / ours_rel.cwiseAbs().maxCoeff();
    }

    // Inverse dynamics of one state: the joint torques that give q''.
    VecN ours_torque;
    const auto ours_id = [&] {
      compute_eom(c, q, qd, s);
      ours_torque = moments_from_generalised(s.B * qdd - s.c);
    };
    const SimTK::Vector no_mobility_forces(n, 0.0);
    SimTK::Vector udot(n), residual;
    const VecN qdd_rel = relative(qdd);
    for (int p = 0; p < n; ++p) udot[p] = qdd_rel[p];
    SimTK::Vector_<SimTK::SpatialVec> weight(sb.matter.getNumBodies());
    const auto theirs_id = [&] {
      sb.set(q, qd);
      sb.system.realize(sb.state, SimTK::Stage::Velocity);
      weight.setToZero();
      for (int p = 0; p < n; ++p)
        sb.matter.addInStationForce(sb.state, sb.pins[p].getMobilizedBodyIndex(),
                                    v3(c.links[p].com_m),
                                    SimTK::Vec3(0, -kGravity * c.links[p].body.mass_kg, 0), weight);
      sb.matter.calcResidualForceIgnoringConstraints(sb.state, no_mobility_forces, weight, udot,
                                                     residual);
    };
    ours_id();
    theirs_id();
    agreement["inverse_dynamics"] = relative_difference(residual, ours_torque);

    // Forward dynamics, loop open and closed (the end point held where it is: a zero absolute
    // acceleration, bench_eom's double support).
    ForwardStep f;
    const auto forward = [&](bool closed) {
      const auto ours = [&, closed] {
        forward_accelerations(c, q, qd, M, Vec2(0, 0), nullptr, closed, Vec2(0, 0), s, f);
      };
      sb.loop_closed(closed);
      const auto theirs = [&] {
        sb.set(q, qd);
        sb.system.realize(sb.state, SimTK::Stage::Acceleration);
      };
      ours();
      theirs();
      agreement[closed ? "forward_double_support" : "forward_single_support"] =
          relative_difference(sb.state.getUDot(), relative(f.qdd));
      return std::pair{ns_per_call(15, 20000,
                                   [&] {
                                     ours();
                                     sink = sink + f.qdd[0];
                                   }),
                       ns_per_call(15, 5000, [&] {
                         theirs();
                         sink = sink + sb.state.getUDot()[0];
                       })};
    };
    const auto [ours_mass_ns, theirs_mass_ns] = std::pair{ns_per_call(15, 20000,
                                                                      [&] {
                                                                        ours_mass();
                                                                        sink = sink + s.B(0, 0);
                                                                      }),
                                                          ns_per_call(15, 5000, [&] {
                                                            theirs_mass();
                                                            sink = sink + Msb(0, 0);
                                                          })};
    const auto [ours_id_ns, theirs_id_ns] = std::pair{ns_per_call(15, 20000,
                                                                  [&] {
                                                                    ours_id();
                                                                    sink = sink + ours_torque[0];
                                                                  }),
                                                      ns_per_call(15, 5000, [&] {
                                                        theirs_id();
                                                        sink = sink + residual[0];
                                                      })};
    const auto [ours_fwd1, theirs_fwd1] = forward(false);
    const auto [ours_fwd2, theirs_fwd2] = forward(true);
    for (const auto& [what, d] : agreement.items())
      if (!(d.get<double>() < kTolerance)) {
        std::cerr << name << " " << what << ": Simbody and ours differ by " << d << " (relative)\n";
        same = false;
      }
    const auto row = [](double ours, double theirs) {
      return nlohmann::json{
          {"orthogait_ns", ours}, {"simbody_ns", theirs}, {"ratio", theirs / ours}};
    };
    out[name] = {{"mass_matrix", row(ours_mass_ns, theirs_mass_ns)},
                 {"inverse_dynamics", row(ours_id_ns, theirs_id_ns)},
                 {"forward_single_support", row(ours_fwd1, theirs_fwd1)},
                 {"forward_double_support", row(ours_fwd2, theirs_fwd2)},
                 {"relative_difference", agreement}};
  }
  std::cout << nlohmann::json({{"benchmark",
                                "the chain in Simbody 3.7 against ours, one thread, ns per call "
                                "(median of 15 batches); ratio = Simbody / ours"},
                               {"results", out}})
                   .dump(1)
            << "\n";
  return same ? 0 : 1;
}
