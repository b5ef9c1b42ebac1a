#pragma once
// The analysis as the files an OpenSim lab compares: inverse-dynamics generalized forces (the
// .sto InverseDynamicsTool writes) and the ground reactions in the external-loads layout.
#include <string>

#include "analysis/types.hpp"

namespace og::api {

// time, hip_flexion_r_moment, knee_angle_r_moment, ankle_angle_r_moment and the same for the left,
// N m: each the net joint moment in its coordinate's positive direction, the sign OpenSim's
// inverse dynamics gives. Hip flexion and ankle dorsiflexion are positive coordinates, so those
// columns are minus our extensor and plantarflexor moments; the knee's coordinate is extension
// positive in gait2392 (its column is our extensor moment) and flexion positive in Rajagopal's
// family (minus it): the family of the request's .mot, gait2392 otherwise, said in the header.
// Times are the request's (the stride's start added back).
std::string inverse_dynamics_sto(const AnalysisResult& r);

// time, then r_ground_force_vx/vy/vz/px/py/pz, l_ground_force_..., r_ground_torque_x/y/z and
// l_ground_torque_...: the ground's force on each foot (N) and its point of application in the lab
// frame (m, the model's ankle plus the CoP's offset, at the height of the foot's heel or toe,
// whichever is lower: the floor under a stance foot), zero where the
// foot is off the ground. Without a hip path the lab frame is unknown: px is then relative to the
// ankle, as the header says. The free moment is not modelled (torques 0).
std::string external_loads_sto(const AnalysisResult& r);

}  // namespace og::api
