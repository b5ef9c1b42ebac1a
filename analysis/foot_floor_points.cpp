#include "foot_floor_points.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace og::api {
namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// One leg's foot-flat samples: each marker projected to the floor (lab y = 0) relative to the
// ankle, in the foot frame; and the ankle's height there.
struct Pooled {
  std::vector<double> heel_x, heel_y, toe_x, toe_y, ankle_y;
};

void add_leg(const LegCentres& leg, Pooled& out) {
  const std::size_t n = std::min({leg.ankle.size(), leg.heel.size(), leg.forefoot.size()});
  if (n == 0) return;
  // Foot flat: the heel down (within kFootFlatWithinM of its lowest) and, of those samples, the
  // forefoot down too; a toe-tip marker's own lowest comes at push-off, not at foot flat.
  double heel_low = 1e9, fore_low = 1e9;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(leg.heel[i].y())) heel_low = std::min(heel_low, leg.heel[i].y());
  const auto heel_down = [&](std::size_t i) {
    return leg.heel[i].y() < heel_low + kFootFlatWithinM && std::isfinite(leg.ankle[i].norm()) &&
           std::isfinite(leg.forefoot[i].norm());
  };
  for (std::size_t i = 0; i < n; ++i)
    if (heel_down(i)) fore_low = std::min(fore_low, leg.forefoot[i].y());
  std::vector<std::size_t> flat;
  std::vector<double> line;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 v = leg.forefoot[i] - leg.heel[i];
    if (heel_down(i) && leg.forefoot[i].y() < fore_low + kFootFlatWithinM)
      flat.push_back(i), line.push_back(std::atan2(v.y(), v.x()));
  }
  if (flat.empty()) return;
  // The sole's zero is the median foot-flat line (as the marker reader's foot angle).
  const double zero = median(line);
  const bool toe = leg.toe.size() >= n;
  for (std::size_t k = 0; k < flat.size(); ++k) {
    const std::size_t i = flat[k];
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(-(line[k] - zero)).toRotationMatrix();
    const Vec2 heel = r * Vec2(leg.heel[i].x() - leg.ankle[i].x(), -leg.ankle[i].y());
    out.heel_x.push_back(heel.x()), out.heel_y.push_back(heel.y());
    out.ankle_y.push_back(leg.ankle[i].y());
    if (!toe) continue;
    const Vec2 t = r * Vec2(leg.toe[i].x() - leg.ankle[i].x(), -leg.ankle[i].y());
    out.toe_x.push_back(t.x()), out.toe_y.push_back(t.y());
  }
}

std::string cm(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f cm", 100 * m);
  return b;
}

}  // namespace

std::optional<FootFloorPoints> foot_floor_points(const SagittalCentres& c, double heel_to_toe_m,
                                                 std::string& why_not) {
  Pooled p;
  for (const LegCentres& leg : c.legs) add_leg(leg, p);
  if (p.heel_x.empty()) {
    why_not = "no heel and forefoot markers at foot flat";
    return std::nullopt;
  }
  FootFloorPoints f;
  f.frames = p.heel_x.size();
  f.ankle_height_m = median(p.ankle_y);
  if (f.ankle_height_m < kAnkleHeightMinM || f.ankle_height_m > kAnkleHeightMaxM) {
    why_not = "the ankle sits " + cm(f.ankle_height_m) +
              " above the lab's vertical zero at foot flat (a floor there would put it " +
              cm(kAnkleHeightMinM) + " to " + cm(kAnkleHeightMaxM) +
              " up): the lab's floor is not at zero";
    return std::nullopt;
  }
  f.heel_m = Vec2(median(p.heel_x), median(p.heel_y));
  f.toe_measured = !p.toe_x.empty();
  f.toe_m = f.toe_measured ? Vec2(median(p.toe_x), median(p.toe_y))
                           : Vec2(f.heel_m.x() + heel_to_toe_m, f.heel_m.y());
  if (f.heel_m.x() >= 0 || f.toe_m.x() <= 0) {
    why_not = "the heel marker is not behind the ankle or the toe not ahead of it at foot flat";
    return std::nullopt;
  }
  return f;
}

}  // namespace og::api
