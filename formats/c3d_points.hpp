#pragma once
// A C3D trial's points by their bare label (a "Subject:" prefix dropped), as 3-D paths in m on the
// lab's frame, each read once, when first asked for, with its short gaps filled (gap_fill.hpp).
// A point the file holds in fewer than `min_frames` frames counts as absent (labs keep labels of
// markers they did not use: empty throughout); of two points with one label, the fuller is read.
#include <map>
#include <string>
#include <vector>

#include "c3d_file.hpp"
#include "clinical_landmarks.hpp"
#include "gap_fill.hpp"

namespace og::api {

class C3dPoints {
 public:
  C3dPoints(const C3dFile& f, double metres_per_unit, std::size_t min_frames, std::string field);

  const Path3* get(const std::string& bare_label);
  PointLookup lookup() {
    return [this](const std::string& n) { return get(n); };
  }

  // The gaps found in the points read so far, and those points' file labels.
  const std::map<std::string, std::vector<MarkerGap>>& gaps() const { return gaps_; }
  std::string label(const std::string& bare) const;
  std::size_t point_index(const std::string& bare) const { return index_.at(bare); }
  std::vector<std::string> unread_labels() const;

 private:
  const C3dFile& f_;
  double scale_;
  std::size_t min_frames_;
  std::string field_;
  std::map<std::string, std::size_t> index_;  // bare label -> point
  std::map<std::string, Path3> read_;
  std::map<std::string, std::vector<MarkerGap>> gaps_;
  std::map<std::string, bool> absent_;
};

// "Subject:RHEE" -> "RHEE" (Vicon Nexus prefixes labels with the subject's name).
std::string bare_label(const std::string& label);

}  // namespace og::api
