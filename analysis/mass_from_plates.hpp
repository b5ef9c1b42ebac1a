#pragma once
// The body mass the force plates carry, against the mass the analysis uses (issue 27). Between
// the same event of the two legs half a stride apart (left toe-off to right toe-off; left heel
// strike to the next right one) the plates' mean vertical force is m (g + dv/dt), dv the body's
// vertical velocity change, which mirrored events of a level walk make about zero. A window counts
// only where at every sample in it each foot in its stance (by the events, open at both ends)
// stands on a plate contact of that foot: then the plates carry the whole weight
// (tools/mass_from_plates.py's rule; docs/clinical_c3d.md, "Body mass from the plates").
#include <optional>
#include <string>
#include <vector>

#include "core/gait_cycle.hpp"
#include "core/support.hpp"
#include "measured_feet.hpp"
#include "types.hpp"

namespace og::api {

// One window the plates carry whole: its name (LTO-RTO or LHS-RHS), its ends in the stride's
// time (s) and the plated feet's mean vertical force over it / g (kg).
struct PlateMassWindow {
  std::string name;
  double from_s = 0, to_s = 0;
  double mass_kg = 0;
};

// The windows the plates carry whole. readings: the plates' [right, left] at time_s (the
// stride's clock, 0 = its right heel strike); plates: the file's contacts and their feet.
std::vector<PlateMassWindow> plate_mass_windows(const std::vector<PlateAssignment>& plates,
                                                const std::vector<MeasuredGrf>& readings,
                                                const std::vector<double>& time_s,
                                                const GaitEvents& events);

// The request's per-foot arrays (grf.right, grf.left) as contacts, for plate_mass_windows: each
// foot's runs of samples where its array gives a whole reading (force and CoP) above
// kPlateLoadedN, named by the array. As for a file's plates (plate_contacts.hpp), a run shorter
// than a stance (unless cut by the array's ends) or lying within the foot's swing is none. A foot
// in its stance that its array reads unloaded or not at all is on no contact, so no window counts
// there. Unlike the file's, a run's ends are its samples above the threshold, not walked back to
// the rise: a window is only the less often whole.
std::vector<PlateAssignment> array_contacts(const MeasuredFeet& feet, const GaitEvents& events);

// The bound (fraction of the mass used) beyond which the plates' mass and the mass used disagree:
// the method's own worst window on the public files that give a mass is 7.0 % (26 windows of 13
// files, RCH.08's LTO-RTO; docs/clinical_c3d.md), and twice that with a margin, 15 %, is crossed
// by no honest file while a kg/lb slip (x2.2) or an adult's default for a child always crosses it.
inline constexpr double kMassDisagreesFraction = 0.15;

// mass_disagrees_with_plates where every window the plates carry whole reads a mass more than
// kMassDisagreesFraction off mass_kg, naming the mass, where it came from (source: the request's
// field or the file's parameter), the window nearest to it and its figure. The mass is not changed.
std::optional<Warning> mass_plates_warning(const std::vector<PlateMassWindow>& windows,
                                           double mass_kg, const std::string& source);

}  // namespace og::api
