#pragma once
// Where a leg's joints and foot contact points are in the lab frame at one kinematic sample: the
// hip's measured path, then down the thigh and shank as the model sees them (their scaled lengths,
// stretched as their markers when the sample carries a stretch), then the foot's heel and toe.
// Force plates report the centre of pressure in the lab frame; the model takes it relative to
// the ankle it moves, so the two must meet through the model's own forward kinematics.
#include "anthropometry.hpp"
#include "gait_cycle.hpp"
#include "gait_kinematics.hpp"

namespace og {

struct FootPositions {
  Vec2 knee_m, ankle_m, heel_m, toe_m;
};

// Needs a sample with a hip path (ks.has_hip); each leg hangs from its own hip.
FootPositions foot_positions(const Body& body, const KinematicSample& ks, Side side);

}  // namespace og
