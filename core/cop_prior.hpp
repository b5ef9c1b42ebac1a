#pragma once
// Residual reduction without force plates (docs/model.md §4). In single support the stance foot's
// centre of pressure (CoP) follows from the whole body's angular balance, and a small fore-aft
// error in the HAT's acceleration (marker noise) moves it by centimetres (docs/model.md §4).
// The foot's own geometry and the stance's timing say where a CoP can be: under the heel at heel
// strike, progressing under the foot to the toe by the other foot's heel strike (CopPrior). The
// estimate combines the two: the HAT's fore-aft acceleration gets the correction that best
// reconciles the kinematic CoP with that prior, each weighted by its uncertainty, in single
// support; in double support, the whole body's CoP with a linear load handover between the feet's
// priors (estimate_hat_correction). The correction is kinematic
// (the HAT's acceleration, nothing else), so every joint moment and the GRF stay consistent.
#include <optional>
#include <vector>

#include "gait_kinematics.hpp"
#include "model.hpp"

namespace og {

struct CopPriorOptions {
  double cop_sd_m = 0.03;        // the prior CoP's uncertainty
  double hat_acc_sd_m_s2 = 1.0;  // the HAT's fore-aft acceleration uncertainty from markers
  // Without a hip path the HAT's acceleration is not measured at all, only what the chain
  // pinned at the foot implies: its uncertainty is then the signal's own size (the SD of
  // Winter's A.3 HAT fore-aft acceleration over the stride, docs/model.md §4).
  double hat_acc_sd_without_hip_path_m_s2 = 2.0;
  // Double support: the uncertainty of the leading foot's share of the load under a linear
  // handover, from how far the plates' shares stray from a linear one (docs/model.md §4). Zero
  // leaves the correction interpolated there.
  double handover_share_sd = 0.1;
  // Double support: where given (k + 1 values at tau = k / K, the trailing foot's share of the
  // vertical load at the fraction tau of the double support elapsed, 1 first and 0 last), the
  // handover prior follows this curve instead of a linear one, with the share's uncertainty
  // handover_share_sd_by_tau at the same points (the plates' spread about the curve): small at
  // the ends, where every plate agrees that one foot carries everything.
  std::vector<double> handover_trailing_share, handover_share_sd_by_tau;
  // Above zero: the correction low-passed over the stride (periodic, zero lag) at this cutoff,
  // the kinematics' own bandwidth, so that it does not step between neighbouring samples where
  // its estimate changes form (single to double support). Zero: as estimated per sample.
  double correction_cutoff_hz = 0;
  // How far the correction may go, in hat_acc_sd_m_s2: beyond it the kinematics lack more than
  // marker noise, and the correction stops there (infinity: it never stops).
  double correction_limit_sd = 3.0;
  // The roll-over's forefoot end, as fractions of the way from the heel point to the toe point
  // (1: the toe point; docs/plantarflexor_peak.md measures both against the plates): where the
  // prior reaches at the other foot's heel strike (its steady pace set by it), and how far it may
  // go at all (the pace kept, the prior held there once it arrives).
  double roll_over_end_fraction = 1.0, roll_over_limit_fraction = 1.0;
};

// The prior CoP of a stance foot relative to its ankle (world x, m): the point a fraction
// `progress` (0..1) of the way from the heel point to the toe point, on the foot at that angle,
// kept where the foot can bear weight (contact_interval_rel_ankle_m): never under a heel raised
// off the floor, which on a toe walker's foot is the whole stance.
double cop_prior_rel_ankle_m(const Foot& foot, double foot_angle_rad, double progress);

// Where the CoP runs over each stance, from the kinematics once. It starts at the back of the heel
// at heel strike and reaches the front of the heel region (kHeelRegionFraction) when the foot is
// flat; then it rolls on at a steady pace and reaches the toe point as the other foot strikes, the
// end of the stance foot's roll-over (Hansen & Childress: the ankle-foot rocker runs from heel
// contact to opposite heel contact). After that the other foot takes the load over (the split's
// handover). The plates' evidence (where their CoP is at foot flat and when it reaches the toe
// point) is in docs/model.md §4, with how far the prior lies from them. The heel rising is no
// milestone: on the plates the CoP is anywhere between half-way and most of the way when the
// heel rises.
class CopPrior {
 public:
  CopPrior(const Foot& foot, const GaitKinematics& kin, double roll_over_end_fraction = 1.0,
           double roll_over_limit_fraction = 1.0);
  // The prior CoP of a loaded foot relative to its ankle (world x, m) at t_s in the stride.
  double rel_ankle_m(Side side, double t_s, double foot_angle_rad) const;

 private:
  struct Stance {
    double strike_s, flat_s, other_strike_s;  // unwrapped past the stride's end for the left
  };
  Foot foot_;
  double end_fraction_, limit_fraction_;
  double stride_s_;
  Stance right_, left_;
  static double flat_from_s(const GaitKinematics& kin, Side side, double start, double end);
};

struct HatCorrection {
  std::vector<double> time_s, ax_m_s2;  // at the samples used
  double rms_m_s2 = 0;
  double cop_shift_rms_m = 0;     // how far it moved the CoP
  std::optional<CopPrior> prior;  // the prior it reconciled the CoP with (for the split)
};

// times_s: the analysis's samples over one stride. In single support the stance foot's CoP is
// reconciled with its prior. In double support the correction interpolated between the
// single-support ones is refined so that the body's CoP lies where a linear load handover puts
// it: between the trailing toe and the leading foot's prior CoP, at the share of the phase elapsed.
HatCorrection estimate_hat_correction(const Model& model, const GaitKinematics& kin,
                                      const std::vector<double>& times_s,
                                      const CopPriorOptions& options = {});

}  // namespace og
