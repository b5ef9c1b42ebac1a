#include "c3d_points.hpp"

#include <algorithm>
#include <cmath>

namespace og::api {
namespace {

constexpr double kMaxPositionM = 1e4;

std::size_t finite_frames(const C3dFile& f, std::size_t p) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.frames; ++i)
    if (std::isfinite(f.points[i * f.point_labels.size() + p][0])) ++n;
  return n;
}

}  // namespace

std::string bare_label(const std::string& label) {
  const auto colon = label.rfind(':');
  return colon == std::string::npos ? label : label.substr(colon + 1);
}

C3dPoints::C3dPoints(const C3dFile& f, double metres_per_unit, std::size_t min_frames,
                     std::string field)
    : f_(f), scale_(metres_per_unit), min_frames_(min_frames), field_(std::move(field)) {
  for (std::size_t p = 0; p < f.point_labels.size(); ++p) {
    const std::string b = bare_label(f.point_labels[p]);
    const auto it = index_.find(b);
    if (it == index_.end() || finite_frames(f, p) > finite_frames(f, it->second)) index_[b] = p;
  }
}

std::string C3dPoints::label(const std::string& bare) const {
  return f_.point_labels[index_.at(bare)];
}

const Path3* C3dPoints::get(const std::string& bare) {
  if (const auto r = read_.find(bare); r != read_.end()) return &r->second;
  if (absent_.contains(bare)) return nullptr;
  const auto it = index_.find(bare);
  if (it == index_.end() || finite_frames(f_, it->second) < min_frames_) {
    absent_[bare] = true;
    return nullptr;
  }
  const std::size_t p = it->second, np = f_.point_labels.size();
  std::vector<std::array<double, 3>> xyz(f_.frames);
  for (std::size_t i = 0; i < f_.frames; ++i) {
    const auto& v = f_.points[i * np + p];
    for (int c = 0; c < 3; ++c) xyz[i][c] = v[c] * scale_;
    const double far = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])}) * scale_;
    if (std::isfinite(far) && far > kMaxPositionM)
      throw RequestError("invalid_c3d", field_,
                         "C3D file: marker '" + f_.point_labels[p] + "' (point " +
                             std::to_string(p + 1) + ") at frame " +
                             std::to_string(f_.first_frame + static_cast<long>(i)) +
                             " lies beyond 10 km: check POINT:UNITS and POINT:SCALE",
                         ErrorKind::kUnprocessable);
  }
  gaps_[bare] = fill_short_gaps(xyz);
  Path3& out = read_[bare];
  for (const auto& v : xyz) out.emplace_back(v[0], v[1], v[2]);
  return &out;
}

std::vector<std::string> C3dPoints::unread_labels() const {
  std::vector<std::string> out;
  for (std::size_t p = 0; p < f_.point_labels.size(); ++p) {
    const std::string b = bare_label(f_.point_labels[p]);
    if (!read_.contains(b) || index_.at(b) != p) out.push_back(f_.point_labels[p]);
  }
  return out;
}

}  // namespace og::api
