#pragma once
// The request's subject-model parts (docs/subject_model.md): "model", the lab's scaled OpenSim
// model ({"format": "osim", "text": "<the .osim's XML>"}), and "static", a static trial in the
// kinematics' file shape ({"format": "trc", "text": ...} or {"format": "c3d", "data_base64": ...})
// whose landmark markers must be the walking trial's. Errors name the field.
#include <nlohmann/json.hpp>

#include "analysis/types.hpp"
#include "formats/clinical_landmarks.hpp"

namespace og::api {

// pose: an OpenSim .mot's kinematics to pose the model with (its thigh, shank and foot angles
// become the model's posed ones, formats/osim_pose.hpp; a warning says why where they cannot),
// or nullptr.
LabModel parse_lab_model(const nlohmann::json& j, KinematicsInput* pose = nullptr);

// walking: the request's kinematics (a marker trial: its landmarks name the markers to match);
// measurements: the request's subject.measurements_m, for a clinical set's joint centres.
SagittalCentres parse_static_trial(const nlohmann::json& j,
                                   const std::optional<KinematicsInput>& walking,
                                   const SubjectMeasurements& measurements = {});

}  // namespace og::api
