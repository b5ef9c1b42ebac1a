#include "model_request.hpp"

#include "formats/base64.hpp"
#include "formats/c3d_input.hpp"
#include "formats/c3d_points.hpp"
#include "formats/marker_kinematics.hpp"
#include "formats/osim_model.hpp"
#include "formats/osim_pose.hpp"
#include "formats/osim_segments.hpp"
#include "formats/trc_landmarks.hpp"
#include "formats/trc_text.hpp"
#include "request_fields.hpp"

namespace og::api {

using nlohmann::json;

LabModel parse_lab_model(const json& j, KinematicsInput* pose) {
  only_keys(object_at(j, "model"), "model", {"format", "text"});
  if (required_text(j, "format", "model") != "osim")
    fail("model.format", "'model.format' must be osim (the lab's scaled OpenSim model)");
  const OsimModel m = parse_osim(required_text(j, "text", "model"), "model.text");
  LabModel lab = osim_segments(m, "model.text");
  if (pose && !pose->mot_coordinates.empty())
    if (const std::string why = pose_segment_angles(m, *pose); !why.empty())
      pose->warnings.push_back(
          {"osim_pose_not_used",
           "the .osim cannot be posed by the .mot (" + why +
               "): the segment angles are the .mot's sagittal sums (thigh = pelvis_tilt + "
               "hip_flexion, ...), not the model's own joint chain",
           "model.text"});
  return lab;
}

SagittalCentres parse_static_trial(const json& j, const std::optional<KinematicsInput>& walking,
                                   const SubjectMeasurements& measurements) {
  only_keys(object_at(j, "static"), "static", {"format", "text", "data_base64"});
  const std::string format = required_text(j, "format", "static");
  if (!walking || walking->landmark_markers.empty())
    fail("static",
         "a static trial goes with a marker walking trial (kinematics.format trc or c3d): its "
         "landmarks are matched to the walking trial's markers");
  if (format != "trc" && format != "c3d")
    fail("static.format", "'static.format' must be trc or c3d");
  const std::string field = format == "trc" ? "static.text" : "static.data_base64";
  try {  // the readers name the kinematics' fields: said here as the static trial's
    if (format == "trc") {
      MarkerTrajectories m = parse_trc(required_text(j, "text", "static"));
      if (walking->turned_about_up) m = turned_about_up(m);
      if (const auto c = clinical_trc_landmarks(m, measurements, field))
        return static_trial_centres(marker_keys(m.names), c->sagittal.landmarks,
                                    &c->sagittal.marker_set, walking->landmark_markers, field);
      return static_trial_centres(m, walking->landmark_markers, field);
    }
    const C3dFile file =
        read_c3d(decode_base64(required_text(j, "data_base64", "static"), field), field);
    const C3dMarkers m = markers_from_c3d(file, field, measurements);
    const std::vector<std::string> labels = marker_keys(file.point_labels);  // as matched
    return static_trial_centres(labels, m.landmarks, &m.marker_set, walking->landmark_markers,
                                field);
  } catch (const RequestError& e) {
    if (e.field.rfind("static", 0) == 0) throw;
    throw RequestError(e.code, field, std::string("the static trial: ") + e.what(), e.kind);
  }
}

}  // namespace og::api
