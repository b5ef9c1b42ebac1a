#pragma once
// A C3D writer for the tests: any of the three processor formats, floating-point or scaled
// integer data, several analog samples per frame, type-2 or type-4 force platforms. Written from
// the format's description, like tools/c3d_write.py (which makes the shipped sample).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace og::test {

enum class C3dProcessor { kIntel = 84, kDec = 85, kMips = 86 };

struct C3dPlate {
  int type = 2;
  std::array<std::array<double, 3>, 4> corners{};  // point units
  std::array<double, 3> origin{0, 0, 40};
  std::vector<int> channels;       // 1-based: 6 (types 1, 2, 4) or 8 (type 3)
  std::vector<double> cal_matrix;  // type 4: 36 values, column-major
};

// One parameter's type, dimensions and values (numbers, or strings padded to one width).
struct C3dParam {
  std::string name;
  int group;
  int type;
  std::vector<int> dims;
  std::vector<double> numbers;
  std::vector<std::string> strings;
};

struct C3dTrial {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool floats = true;
  double point_scale = 0.1;  // integer data: point units per count
  double rate_hz = 100;
  int first_frame = 1;
  std::string point_units = "mm";
  std::vector<std::string> point_labels;
  // frames[i][p]: x, y, z; nullopt for a gap
  std::vector<std::vector<std::optional<std::array<double, 3>>>> frames;
  std::vector<std::string> analog_labels, analog_units;
  std::vector<std::vector<double>> analogs;  // [sample][channel], physical units
  int analog_per_frame = 1;
  double analog_scale = 1;            // integer data: physical units per count (ANALOG:SCALE)
  std::vector<double> analog_scales;  // per channel instead, when given
  std::vector<C3dPlate> plates;
  // More parameters, written after the standard ones: group 1 POINT, 2 ANALOG, 3 FORCE_PLATFORM,
  // 4 onwards the extra_groups in order.
  std::vector<C3dParam> extra;
  std::vector<std::string> extra_groups;
};

class C3dBytes {
 public:
  explicit C3dBytes(C3dProcessor p) : p_(p) {}
  void u8(int v) { out.push_back(static_cast<char>(v & 0xff)); }
  void i16(int v) {
    const auto u = static_cast<std::uint16_t>(v);
    if (p_ == C3dProcessor::kMips) {
      u8(u >> 8);
      u8(u);
    } else {
      u8(u);
      u8(u >> 8);
    }
  }
  void f32(double v) {
    std::uint32_t w = std::bit_cast<std::uint32_t>(static_cast<float>(v));
    if (p_ == C3dProcessor::kDec) {
      // No negative zero: a sign bit with a zero exponent is DEC's reserved operand.
      w = std::bit_cast<std::uint32_t>(static_cast<float>(v == 0 ? 0.0 : v * 4));
      w = w << 16 | w >> 16;
    }
    if (p_ == C3dProcessor::kMips) {
      u8(w >> 24), u8(w >> 16), u8(w >> 8), u8(w);
    } else {
      u8(w), u8(w >> 8), u8(w >> 16), u8(w >> 24);
    }
  }
  void pad() {
    while (out.size() % 512) u8(0);
  }
  std::string out;

 private:
  C3dProcessor p_;
};

// More points, up to `total`: "P<k>" standing at (k, 2, 3) in every frame.
inline void add_points(C3dTrial& t, int total) {
  for (int k = static_cast<int>(t.point_labels.size()); k < total; ++k) {
    t.point_labels.push_back(std::string("P").append(std::to_string(k)));
    for (auto& frame : t.frames) frame.push_back(std::array<double, 3>{1.0 * k, 2, 3});
  }
}

inline std::string c3d_file(const C3dTrial& t) {
  const int points = static_cast<int>(t.point_labels.size());
  const int channels = static_cast<int>(t.analog_labels.size());
  const int frames = static_cast<int>(t.frames.size());
  const double scale = t.floats ? -t.point_scale : t.point_scale;
  const auto chars = [](std::string name, int g, const std::vector<std::string>& s) {
    std::size_t w = 1;
    for (const auto& x : s) w = std::max(w, x.size());
    return C3dParam{name, g, -1, {static_cast<int>(w), static_cast<int>(s.size())}, {}, s};
  };
  std::vector<C3dParam> params = {
      {"USED", 1, 2, {}, {static_cast<double>(points)}, {}},
      {"SCALE", 1, 4, {}, {scale}, {}},
      {"RATE", 1, 4, {}, {t.rate_hz}, {}},
      {"DATA_START", 1, 2, {}, {0}, {}},
      chars("LABELS", 1, t.point_labels),
      {"UNITS", 1, -1, {static_cast<int>(t.point_units.size())}, {}, {t.point_units}},
      {"USED", 2, 2, {}, {static_cast<double>(channels)}, {}},
      {"GEN_SCALE", 2, 4, {}, {1.0}, {}},
      {"RATE", 2, 4, {}, {t.rate_hz * t.analog_per_frame}, {}},
  };
  // A dimension holds at most 255: more channels continue in LABELS2, SCALE2, ...
  for (int from = 0, part = 1; from < channels; from += 255, ++part) {
    const int n = std::min(255, channels - from);
    const std::string suffix = part == 1 ? "" : std::to_string(part);
    const auto slice = [&](const std::vector<std::string>& v) {
      return std::vector<std::string>(v.begin() + from, v.begin() + from + n);
    };
    params.push_back(chars("LABELS" + suffix, 2, slice(t.analog_labels)));
    params.push_back(chars("UNITS" + suffix, 2, slice(t.analog_units)));
    std::vector<double> scale(n, t.analog_scale);
    if (!t.analog_scales.empty())
      scale.assign(t.analog_scales.begin() + from, t.analog_scales.begin() + from + n);
    params.push_back({"SCALE" + suffix, 2, 4, {n}, scale, {}});
    params.push_back({"OFFSET" + suffix, 2, 2, {n}, std::vector<double>(n, 0.0), {}});
  }
  const int n = static_cast<int>(t.plates.size());
  params.push_back({"USED", 3, 2, {}, {static_cast<double>(n)}, {}});
  if (n) {
    std::size_t width = 6;
    for (const auto& p : t.plates) width = std::max(width, p.channels.size());
    C3dParam type{"TYPE", 3, 2, {n}, {}, {}}, corners{"CORNERS", 3, 4, {3, 4, n}, {}, {}},
        origin{"ORIGIN", 3, 4, {3, n}, {}, {}},
        channel{"CHANNEL", 3, 2, {static_cast<int>(width), n}, {}, {}},
        cal{"CAL_MATRIX", 3, 4, {6, 6, n}, {}, {}};
    for (const auto& p : t.plates) {
      type.numbers.push_back(p.type);
      for (const auto& c : p.corners)
        corners.numbers.insert(corners.numbers.end(), c.begin(), c.end());
      origin.numbers.insert(origin.numbers.end(), p.origin.begin(), p.origin.end());
      channel.numbers.insert(channel.numbers.end(), p.channels.begin(), p.channels.end());
      channel.numbers.resize(channel.numbers.size() + (width - p.channels.size()), 0.0);
      if (p.cal_matrix.size() == 36)
        cal.numbers.insert(cal.numbers.end(), p.cal_matrix.begin(), p.cal_matrix.end());
      else
        for (int i = 0; i < 36; ++i) cal.numbers.push_back(i % 7 == 0 ? 1.0 : 0.0);
    }
    params.insert(params.end(), {type, corners, origin, channel, cal});
  }
  params.insert(params.end(), t.extra.begin(), t.extra.end());
  std::vector<std::string> groups = {"POINT", "ANALOG", "FORCE_PLATFORM"};
  groups.insert(groups.end(), t.extra_groups.begin(), t.extra_groups.end());
  const auto section = [&](int data_start) {
    params[3].numbers = {static_cast<double>(data_start)};
    C3dBytes b(t.processor);
    for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
      const std::string name = groups[g];
      b.u8(static_cast<int>(name.size()));
      b.u8(-(g + 1));
      b.out += name;
      b.i16(3);  // the offset word, the description's length byte
      b.u8(0);
    }
    for (std::size_t k = 0; k < params.size(); ++k) {
      const C3dParam& p = params[k];
      C3dBytes body(t.processor);
      body.u8(p.type);
      body.u8(static_cast<int>(p.dims.size()));
      for (int d : p.dims) body.u8(d);
      if (p.type == -1)
        for (const auto& s : p.strings) body.out += s + std::string(p.dims[0] - s.size(), ' ');
      for (double v : p.numbers) p.type == 4 ? body.f32(v) : body.i16(static_cast<int>(v));
      body.u8(0);
      b.u8(static_cast<int>(p.name.size()));
      b.u8(p.group);
      b.out += p.name;
      b.i16(k + 1 == params.size() ? 0 : static_cast<int>(2 + body.out.size()));
      b.out += body.out;
    }
    return b.out;
  };
  const int blocks = static_cast<int>((4 + section(0).size() + 511) / 512);
  C3dBytes f(t.processor);
  // Header.
  f.u8(2), f.u8(0x50);
  // The header's frame numbers are 16-bit: a longer trial's last frame stops at 65535 there.
  f.i16(points), f.i16(channels * t.analog_per_frame), f.i16(t.first_frame),
      f.i16(std::min(t.first_frame + frames - 1, 65535)), f.i16(0);
  f.f32(scale);
  f.i16(2 + blocks), f.i16(t.analog_per_frame);
  f.f32(t.rate_hz);
  f.pad();
  f.u8(1), f.u8(0x50), f.u8(blocks), f.u8(static_cast<int>(t.processor));
  f.out += section(2 + blocks);
  f.pad();
  for (int i = 0; i < frames; ++i) {
    for (const auto& x : t.frames[i]) {
      for (int k = 0; k < 3; ++k) {
        const double v = x ? (*x)[k] : 0.0;
        t.floats ? f.f32(v) : f.i16(static_cast<int>(std::lround(v / t.point_scale)));
      }
      t.floats ? f.f32(x ? 0.0 : -1.0) : f.i16(x ? 0 : -1);
    }
    for (int s = i * t.analog_per_frame; s < (i + 1) * t.analog_per_frame; ++s)
      for (int c = 0; c < channels; ++c) {
        const double v = t.analogs[s][c];
        const double scale = t.analog_scales.empty() ? t.analog_scale : t.analog_scales[c];
        t.floats ? f.f32(v / scale) : f.i16(static_cast<int>(std::lround(v / scale)));
      }
  }
  f.pad();
  return f.out;
}

// A type-2 plate's six channels (N, N mm) for the ground's force on the body (lab frame) at
// `cop` (lab frame, point units, on the surface): tools/c3d_write.py's plate_channels.
inline std::vector<double> plate_channels(const std::array<double, 3>& on_body,
                                          const std::array<double, 3>& cop, const C3dPlate& p) {
  using V = std::array<double, 3>;
  const auto sub = [](V a, V b) { return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  const auto dot = [](V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const auto cross = [](V a, V b) {
    return V{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const auto unit = [&](V a) {
    const double n = std::sqrt(dot(a, a));
    return V{a[0] / n, a[1] / n, a[2] / n};
  };
  const auto& c = p.corners;
  const V x = unit(sub(c[0], c[1]));
  const V z = unit(cross(x, sub(c[0], c[3])));
  const V y = cross(z, x);
  V centre{};
  for (const auto& k : c)
    for (int i = 0; i < 3; ++i) centre[i] += k[i] / 4;
  const V f{-on_body[0], -on_body[1], -on_body[2]};
  const V fp{dot(f, x), dot(f, y), dot(f, z)};
  const V r = sub(cop, centre);
  const V ms = cross(V{dot(r, x), dot(r, y), 0}, fp);
  const V o{-p.origin[0], -p.origin[1], -p.origin[2]};
  const V fo = cross(fp, o);
  return {fp[0], fp[1], fp[2], ms[0] - fo[0], ms[1] - fo[1], ms[2] - fo[2]};
}

// The same load as a type-1 plate's channels: Fx, Fy, Fz (N, plate axes), the centre of
// pressure's x and y relative to the surface centre (point units, plate axes) and Tz (0).
inline std::vector<double> plate_channels_type1(const std::array<double, 3>& on_body,
                                                const std::array<double, 3>& cop,
                                                const C3dPlate& p) {
  const std::vector<double> t2 = plate_channels(on_body, cop, p);
  // Back to the moments about the surface centre (plate_channels moved them by F x -origin),
  // whose (-My, Mx) / Fz is the centre of pressure.
  const double ox = -p.origin[0], oy = -p.origin[1], oz = -p.origin[2];
  const double mx = t2[3] + (t2[1] * oz - t2[2] * oy), my = t2[4] + (t2[2] * ox - t2[0] * oz);
  return {t2[0], t2[1], t2[2], -my / t2[2], mx / t2[2], 0};
}

// The same load as a type-3 (Kistler) plate's eight channels: Fx12, Fx34, Fy14, Fy23, Fz1..Fz4,
// its sensors at (+-a, +-b) with ORIGIN (a, b, az0), the forces split evenly where the moments
// leave them free.
inline std::vector<double> plate_channels_type3(const std::array<double, 3>& on_body,
                                                const std::array<double, 3>& cop,
                                                const C3dPlate& p) {
  const std::vector<double> t1 = plate_channels_type1(on_body, cop, p);
  const double fx = t1[0], fy = t1[1], fz = t1[2], cx = t1[3], cy = t1[4];
  // ORIGIN as the readers take it: negated when its z is positive.
  const double flip = p.origin[2] > 0 ? -1 : 1;
  const double a = flip * p.origin[0], b = flip * p.origin[1], z = flip * p.origin[2];
  // Mx = b (fz1 + fz2 - fz3 - fz4) + Fy z = cy Fz; My = a (fz2 + fz3 - fz1 - fz4) - Fx z = -cx Fz.
  const double pp = (cy * fz - fy * z) / b, q = (-cx * fz + fx * z) / a;
  return {fx / 2,
          fx / 2,
          fy / 2,
          fy / 2,
          (fz + pp - q) / 4,
          (fz + pp + q) / 4,
          (fz - pp + q) / 4,
          (fz - pp - q) / 4};
}

}  // namespace og::test
