#pragma once
// The support policy (docs/model.md §3): for one kinematic sample, which foot roots the chain,
// whether the double-support loop is closed, and the ground force on the trailing foot (the
// split). Inverse dynamics and the moment fit both take their chain and split from here, so they
// agree by construction.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "chain_evaluation.hpp"
#include "cop_prior.hpp"
#include "gait_cycle.hpp"
#include "model.hpp"

namespace og {

enum class DoubleSupportSplit {
  kMinEffort,         // min sum of squared joint moments (all six joints weight 1 N^-2 m^-2;
                      // foot7's ground pivot moment is not an effort and has weight 0), neither
                      // foot's vertical force negative
  kSmoothTransition,  // after Ren et al. 2008: the trailing foot's force decays from its value
                      // at the leading heel strike as exp(-(tau/0.4)^2), tau = fraction of the
                      // double-support time elapsed
  kFootContact,       // least effort where the feet's contact allows it: no foot pulls on the
                      // floor or slips (friction 0.8), and the leading foot's centre of pressure
                      // lies where that foot touches the floor (its heel while it rolls on the
                      // heel, anywhere under it when flat); the trailing foot pushes at its toe
  kLinearHandover,    // the trailing foot's vertical load falls linearly from the whole load at
                      // the leading heel strike to zero at its own toe-off (the handover share
                      // prior carried to toe-off); its fore-aft force by least effort within
                      // friction. Continuous with single support at both ends by construction
};

struct MeasuredContact {
  Vec2 force_n{0, 0};          // ground on foot
  Vec2 cop_rel_ankle_m{0, 0};  // point of force relative to that ankle's joint centre
  // A zero reading from the foot's heel strike to its plate's onset, which follows within a
  // sample or two: the foot is in its stance by the events but has not landed on the plate yet
  // (mark_not_landed, landing.hpp, says where).
  bool not_landed = false;
};
using MeasuredGrf = std::array<std::optional<MeasuredContact>, 2>;  // [right, left]

// A force plate's reading at one instant as a measured contact: its force at its centre of
// pressure; where it reads no load (fy <= 0), a measured zero load even though it has no centre of
// pressure (labs write none there). A reading with any other missing value is a gap: nothing.
std::optional<MeasuredContact> plate_reading(Vec2 force_n, Vec2 cop_rel_ankle_m);

// The reference motion at any time of the cycle.
using KinematicSource = std::function<KinematicSample(double t_s)>;

struct SupportChoice {
  Side root = Side::kRight;
  bool loop_closed = false;  // both feet carry load: the chain's end is held
  Vec2 end_force_n{0, 0};    // ground on the end (trailing) foot, zero when the loop is open
  Vec2 end_point_m{0, 0};    // where it acts, relative to the end ankle (world axes)
  bool split_free = false;   // least effort chose it freely (no bound active)
};

// Decides the support at one sample and leaves `e` evaluated with the chosen root. `kin` is only
// read by the smooth transition (the load at the leading heel strike). With a CoP prior the
// foot-contact split holds the leading foot's CoP at it where the contact allows: the CoP the
// residual reduction gives that foot in single support, so it does not jump at the phase change.
// Where the leading foot's plate reads it not_landed, the sample is solved as single support on
// the other foot: the chain is not pinned at a foot still in its swing.
SupportChoice choose_support(const Model& model, const KinematicSample& ks, const Phase& phase,
                             double t_s, DoubleSupportSplit split, const MeasuredGrf& measured,
                             const KinematicSource& kin, ChainEvaluation& e,
                             const CopPrior* cop_prior = nullptr);

// The least-effort ground force on the end point (DoubleSupportSplit::kMinEffort) for the
// generalised forces Q = B q'' - c of an evaluated chain. keep_feet_on_floor: where the least
// effort would have a foot pull on the floor (negative vertical force), that foot carries nothing
// and the other everything (*unloaded says so).
Vec2 min_effort_end_force(const ChainEvaluation& e, const VecN& Q, bool keep_feet_on_floor = false,
                          bool* unloaded = nullptr);

// The loop's least-effort projection: M -> the torques that move the chain as M does with the
// least effort, Pi M = M - G (G^T W G)^-1 G^T W M (the weights of min_effort_end_force), where G's
// columns are the moments of a unit end force. The moment fit searches within its range.
MatN least_effort_projection(const ChainEvaluation& e);

// The foot-contact split (DoubleSupportSplit::kFootContact) for an evaluated chain rooted at the
// leading foot, whose sample `ks` gives the foot's angle. With leading_cop_rel_ankle_m the
// leading foot's CoP is held there (within where the foot touches the floor). Constraints that
// the kinematics cannot meet together are relaxed in order: the held CoP to the nearest one the
// feet can reach on the contact interval (without a held CoP: anywhere on it, with least effort),
// then within kContactReachM past it; then the centre of pressure dropped, then friction.
Vec2 foot_contact_end_force(const Model& model, const ChainEvaluation& e, const VecN& Q,
                            const KinematicSample& ks,
                            std::optional<double> leading_cop_rel_ankle_m = std::nullopt);

// One linear constraint c . f <= d on the trailing foot's force f (N).
struct HalfPlane {
  Eigen::Vector2d c;
  double d;
};

// min f' A f - 2 b' f subject to every half-plane, two unknowns: the free minimum, or on one
// constraint line, or at a corner of two, whichever feasible candidate costs least; nothing when
// none is feasible.
std::optional<Eigen::Vector2d> minimise_on_polygon(const Eigen::Matrix2d& A,
                                                   const Eigen::Vector2d& b,
                                                   const std::vector<HalfPlane>& constraints);

// The half-planes foot_contact_end_force minimises the effort on, after its relaxations (the same
// arguments): the floor and friction, and the leading CoP's window it ended with. Empty where no
// vertical load is left to share (the split then returns zero).
std::vector<HalfPlane> foot_contact_constraints(
    const Model& model, const ChainEvaluation& e, const VecN& Q, const KinematicSample& ks,
    std::optional<double> leading_cop_rel_ankle_m = std::nullopt);

// The linear-handover split (DoubleSupportSplit::kLinearHandover) for an evaluated chain rooted
// at the leading foot: the trailing foot carries trailing_share (1 at the leading heel strike, 0
// at its toe-off) of the vertical load, and the fore-aft force of least effort that lets neither
// foot slip (friction 0.8); where no fore-aft force does, the same share of it.
Vec2 linear_handover_end_force(const Model& model, const ChainEvaluation& e, const VecN& Q,
                               const KinematicSample& ks, double trailing_share);

// The root foot's centre of pressure relative to its ankle (world x) from the chain's root moment
// M_0 and the root foot's load f_root: foot7's pivot is on the floor, CoP = pivot + M_0 / F_y;
// paper6's foot is massless about the pinned ankle, CoP = (M_0 + y_floor F_x) / F_y with y_floor
// the lower of heel and toe. NaN where the load is min_load_n or less: no CoP to speak of.
double root_cop_rel_ankle_m(const Model& model, const ChainEvaluation& e, double foot_angle_rad,
                            const Vec2& f_root_n, double root_moment_nm, double min_load_n);

// How far past the contact interval the split may still place the leading CoP when the
// kinematics leave it none on the interval (in double support as the HAT correction saturates).
// The same 5 cm the plausibility checks accept a CoP as on the foot within: farther, the
// kinematics themselves are at fault, and no CoP choice can mend them.
inline constexpr double kContactReachM = 0.05;
inline constexpr double kFlatFootToleranceRad = 5.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kHeelRegionFraction = 0.25;
// How high above the floor a point of the model's rigid sole (the heel-toe line) can still bear
// weight: the real foot is not rigid (its heel pad compresses in walking, and the forefoot bends
// at the toes). On the plates, the CoP lies on a part of the rigid sole within this height
// wherever a heel is raised, and not much higher over the whole stance (more only in a loading
// response's first samples); the figures per recording are in docs/model.md §3 (the foot-contact
// split), and tests/unit/test_support.cpp checks the plates against the contact.
inline constexpr double kSoleOnFloorM = 0.01;

// Where the root foot can bear weight, as its centre of pressure relative to its ankle (world x).
// Toes-up by kFlatFootTolerance or more: the heel region. The heel point is the back of the heel
// (its marker on the floor); the heel bears weight through its pad, which reaches
// kHeelRegionFraction of the way to the toe. The plates put the CoP about that far forward while
// the foot still rolls on its heel (docs/model.md §3 has each foot's figure). Less toes-up, the
// whole sole, narrowing linearly to the heel region. Toes-down (the heel raised): the part of the
// sole within kSoleOnFloorM of the floor, from the whole sole when flat to the toe point as the
// heel rises; a heel off the floor bears no weight, whether the heel rose in push-off or never came
// down (toe walking).
std::array<double, 2> contact_interval_rel_ankle_m(const Foot& foot, double foot_angle_rad);

}  // namespace og
