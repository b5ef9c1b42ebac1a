#pragma once
// C3D, the motion-capture labs' binary file (markers and analog channels, e.g. force plates, on
// one clock), read from its bytes: the header block, the parameter section (groups such as POINT,
// ANALOG, FORCE_PLATFORM and their parameters) and the frames. Intel, DEC and MIPS files, integer
// (scaled) or floating-point data. Nothing is assumed about the file: every count is checked
// against the bytes there are before anything is allocated, and every fault is a RequestError
// (422) on `field` whose message names the byte offset, the parameter, the frame or the channel.
// Where the header and the parameters disagree the parameters are read, as ezc3d reads them
// (frames from TRIAL:ACTUAL_START/END_FIELD or POINT:FRAMES, analog samples per frame from
// ANALOG:RATE / POINT:RATE), and `warnings` says so.
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/types.hpp"

namespace og::api {

struct C3dParameter {
  int type = 0;                 // -1 characters, 1 byte, 2 16-bit integer, 4 float
  std::vector<int> dims;        // empty: a scalar
  std::vector<double> numbers;  // numeric parameters, in the file's (first index fastest) order
  std::vector<std::string> strings;  // character parameters: one per dims[0] characters, trimmed
};

struct C3dFile {
  std::map<std::string, C3dParameter> parameters;  // "GROUP:NAME", upper case
  long first_frame = 1;  // 1-based, as the header counts (a header's 0 read as 1)
  double point_rate_hz = 0, analog_rate_hz = 0;
  std::string point_units = "mm";
  std::vector<std::string> point_labels;  // POINT:LABELS (+ LABELS2, ...), "" where unnamed
  std::vector<std::string> analog_labels, analog_units;
  std::size_t frames = 0, analog_per_frame = 0;  // analog samples per point frame
  // points[frame * point_labels.size() + point]: x, y, z in point_units; NaN where the file marks
  // the point invalid (a negative residual) or holds no finite number.
  std::vector<std::array<double, 3>> points;
  // analogs[sample * analog_labels.size() + channel], sample = frame * analog_per_frame + subframe:
  // (raw - ANALOG:OFFSET) * ANALOG:SCALE * ANALOG:GEN_SCALE, in the channel's ANALOG:UNITS.
  std::vector<double> analogs;
  // 0-based channels that ANALOG:SCALE or OFFSET lists no value for (read unscaled, in counts)
  std::vector<std::size_t> channels_without_scale;
  std::vector<Warning> warnings;  // the header and the parameters disagreeing, and how it was read

  const C3dParameter* parameter(const std::string& group_colon_name) const;
};

C3dFile read_c3d(std::string_view bytes, const std::string& field);

}  // namespace og::api
