#include "hat_com_calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "inverse_dynamics.hpp"
#include "model.hpp"

namespace og {
namespace {

constexpr double kRangeOfHeight = 0.06;
constexpr int kIterations = 30;
// Ties (a zero excursion over a range of offsets) go to the smallest offset.
constexpr double kPreferTable = 1e-4;

}  // namespace

Body with_hat_com_offset(Body body, double offset_x_m) {
  body.hat.com_m.x() += offset_x_m;
  return body;
}

HatComCalibration calibrate_hat_com(const Body& body, Preset preset, const GaitKinematics& kin,
                                    const std::vector<double>& times_s) {
  const auto ph = phases(kin.events());
  std::vector<double> single;
  for (double t : times_s)
    if (phase_at(ph, t).kind == PhaseKind::kSingleSupport) single.push_back(t);
  // The offset moves the HAT's COM, so its acceleration and the ground force are linear in it and
  // the moment about the root pivot quadratic: per sample, fy and N = cop * fy from three inverse
  // dynamics passes give the CoP at any offset exactly.
  const double range = kRangeOfHeight * body.height_m;
  const std::array<double, 3> at = {-range, 0.0, range};
  std::array<std::vector<InverseDynamicsSample>, 3> pass;
  const std::vector<KinematicSample> samples = kin.sample(single);  // the same for each pass
  for (int k = 0; k < 3; ++k)
    pass[k] = inverse_dynamics(make_model(with_hat_com_offset(body, at[k]), preset), kin, single,
                               samples, {});
  const auto excursion_ms = [&](double dx) {
    const double u = dx / range;  // -1, 0, 1 at the three passes
    const double l0 = u * (u - 1) / 2, l1 = 1 - u * u, l2 = u * (u + 1) / 2;  // Lagrange basis
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < single.size(); ++i) {
      const int root = static_cast<int>(pass[1][i].root);
      double fy = 0, moment = 0;
      bool loaded = true;
      for (int k = 0; k < 3; ++k) {
        const double f = pass[k][i].grf_n[root].y(), cop = pass[k][i].cop_rel_ankle_x_m[root];
        loaded = loaded && std::isfinite(cop);
        const double w = k == 0 ? l0 : k == 1 ? l1 : l2;
        fy += w * f;
        moment += w * cop * f;
      }
      if (!loaded) continue;
      const double cop = moment / fy;
      const double beyond = std::max({0.0, cop - body.foot.toe_m.x(), body.foot.heel_m.x() - cop});
      sum += beyond * beyond;
      ++n;
    }
    return n ? sum / n : 0.0;
  };
  const auto cost = [&](double dx) { return excursion_ms(dx) + kPreferTable * dx * dx; };
  const double phi = (std::sqrt(5.0) - 1) / 2;
  double a = -range, b = range;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = cost(c), fd = cost(d);
  for (int i = 0; i < kIterations; ++i) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - phi * (b - a), fc = cost(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + phi * (b - a), fd = cost(d);
    }
  }
  HatComCalibration r;
  r.offset_x_m = 0.5 * (a + b);
  r.excursion_rms_before_m = std::sqrt(excursion_ms(0.0));
  r.excursion_rms_after_m = std::sqrt(excursion_ms(r.offset_x_m));
  return r;
}

}  // namespace og
