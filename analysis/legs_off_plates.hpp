#pragma once
// The lab's processing (options.processing plug_in_gait: markers at 30 Hz, plates raw) is for
// the legs solved from a plate, the moments the lab computes and the file carries. A leg's sample
// not solved from a plate is solved from the kinematics' total force less the plates' (or as a
// swing leg), and the whole body's accelerations at 30 Hz put up to 0.9 BW of marker noise on
// such a foot's load (c3d.org gait-pig-nz: the left foot's fore-aft force -0.33, +0.69, +0.93 BW
// over three samples; with the plates filtered at 6 Hz beside those kinematics the same): those
// samples take OrthoGait's own processing, at which the kinematics-only moments are calibrated
// (docs/stride_edges.md, "The lab's processing only under a plate").
#include <vector>

#include "core/inverse_dynamics.hpp"
#include "core/moment_fit.hpp"

namespace og::api {

// lab: the inverse dynamics under the lab's processing; own: under OrthoGait's own, on the same
// samples. Where neither solves a leg from a plate, its three joint moments, its foot's load and
// CoP and the total force become own's (the sample whole where that holds for both legs, but its
// joint angles, the kinematics the response shows). A leg either solves from a plate keeps the
// lab's: where only own's filtered plate reaches it (its force spread before the onset), the raw
// plate the lab reads carries nothing there. Nothing moves where both legs are on plates.
void own_processing_off_plates(std::vector<InverseDynamicsSample>& lab,
                               const std::vector<InverseDynamicsSample>& own);

// The same for the fit: where neither inverse dynamics (lab_id, own_id: before or after the
// above, whose plate flags it leaves) solves a leg from a plate, its fitted moments and its
// foot's fitted load become own's fit's (the total force too); the simulated angles stay lab's.
void own_fit_off_plates(FitResult& lab, const FitResult& own,
                        const std::vector<InverseDynamicsSample>& lab_id,
                        const std::vector<InverseDynamicsSample>& own_id);

}  // namespace og::api
