#include "c3d_file.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>

#include "analysis/types.hpp"

namespace og::api {
namespace {

constexpr std::size_t kBlock = 512;

enum class Processor { kIntel, kDec, kMips };

std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return s;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  std::size_t start = 0;
  while (start < s.size() && s[start] == ' ') ++start;
  return s.substr(start);
}

// The bytes and the file's number formats; every read is bounds-checked.
class Bytes {
 public:
  Bytes(std::string_view b, std::string field) : b_(b), field_(std::move(field)) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw RequestError("invalid_c3d", field_, "C3D file: " + message, ErrorKind::kUnprocessable);
  }

  std::size_t size() const { return b_.size(); }

  // [pos, pos + n) lies in the file, else the error names what ran past its end.
  void need(std::uint64_t pos, std::uint64_t n, const std::string& what) const {
    if (pos > b_.size() || n > b_.size() - pos)
      fail(what + " (bytes " + std::to_string(pos) + " to " + std::to_string(pos + n) +
           ") runs past the end of the file (" + std::to_string(b_.size()) + " bytes): truncated?");
  }

  std::uint8_t u8(std::size_t pos) const { return static_cast<std::uint8_t>(b_[pos]); }
  int i8(std::size_t pos) const { return static_cast<std::int8_t>(u8(pos)); }
  int u16(std::size_t pos) const {
    return processor_ == Processor::kMips ? u8(pos) << 8 | u8(pos + 1) : u8(pos + 1) << 8 | u8(pos);
  }
  int i16(std::size_t pos) const { return static_cast<std::int16_t>(u16(pos)); }
  double f32(std::size_t pos) const {
    std::uint32_t w = processor_ == Processor::kMips
                          ? std::uint32_t{u8(pos)} << 24 | std::uint32_t{u8(pos + 1)} << 16 |
                                std::uint32_t{u8(pos + 2)} << 8 | u8(pos + 3)
                          : std::uint32_t{u8(pos + 3)} << 24 | std::uint32_t{u8(pos + 2)} << 16 |
                                std::uint32_t{u8(pos + 1)} << 8 | u8(pos);
    if (processor_ != Processor::kDec) return std::bit_cast<float>(w);
    // VAX F-floating: the two 16-bit halves swapped against IEEE, and an exponent bias of 129
    // (hidden bit 0.1f) where IEEE's is 127 (1.f): a factor of 4.
    w = w << 16 | w >> 16;
    return std::bit_cast<float>(w) / 4.0;
  }
  std::string text(std::size_t pos, std::size_t n) const { return std::string(b_.substr(pos, n)); }

  void set_processor(Processor p) { processor_ = p; }

 private:
  std::string_view b_;
  std::string field_;
  Processor processor_ = Processor::kIntel;
};

std::string at(std::size_t pos) { return "byte " + std::to_string(pos); }

// One parameter's type, dimensions and values from its record's content (`where` names it in
// errors); values_end is the byte after its values.
C3dParameter read_parameter(const Bytes& b, std::size_t content, std::size_t end,
                            const std::string& where, std::size_t& values_end) {
  C3dParameter p;
  if (content + 2 > end) b.fail(where + ": the record ends before its type");
  p.type = b.i8(content);
  if (p.type != -1 && p.type != 1 && p.type != 2 && p.type != 4)
    b.fail(where + ": type " + std::to_string(p.type) +
           " is none of -1 (characters), 1 (byte), 2 (integer) and 4 (float)");
  const std::size_t ndims = b.u8(content + 1);
  if (content + 2 + ndims > end) b.fail(where + ": its dimensions run past the section's end");
  // An element is as wide as its type (a character 1 byte, a float 4), and the values must
  // fit in what is left of the section after the dimensions. The product saturates (it
  // cannot overflow), and a zero dimension anywhere makes it 0: Vicon writes empty
  // DESCRIPTIONS as 80 x 0.
  const std::size_t width = static_cast<std::size_t>(std::abs(p.type));
  const std::size_t data = content + 2 + ndims;
  constexpr std::uint64_t kSaturated = std::uint64_t{1} << 40;
  std::uint64_t count = 1;
  for (std::size_t d = 0; d < ndims; ++d) {
    p.dims.push_back(b.u8(content + 2 + d));
    count = std::min(kSaturated, count * static_cast<std::uint64_t>(p.dims.back()));
  }
  if (data + count * width > end)
    b.fail(where + ": its " + std::to_string(count) +
           " values run past the parameter section's end (" + at(end) + ")");
  if (p.type == -1) {
    const std::size_t len = p.dims.empty() ? count : static_cast<std::size_t>(p.dims[0]);
    const std::size_t strings = len == 0 ? 0 : count / len;
    for (std::size_t s = 0; s < strings; ++s)
      p.strings.push_back(trimmed(b.text(data + s * len, len)));
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t q = data + i * width;
      p.numbers.push_back(p.type == 1 ? b.i8(q) : p.type == 2 ? b.i16(q) : b.f32(q));
    }
  }
  values_end = data + count * width;
  return p;
}

// The parameter section: groups (negative id) and parameters (positive id: their group's).
// Returns the byte after the last record read.
std::size_t read_parameters(const Bytes& b, std::size_t start, std::size_t end, C3dFile& f) {
  std::map<int, std::string> groups;
  std::vector<std::pair<int, std::pair<std::string, C3dParameter>>> params;
  std::size_t pos = start, reached = start;
  while (pos + 2 <= end) {
    const int length = b.i8(pos), id = b.i8(pos + 1);
    if (length == 0 || id == 0) break;  // the section's end
    const std::size_t n = static_cast<std::size_t>(std::abs(length));
    if (pos + 4 + n > end)
      b.fail(at(pos) + ": a parameter record runs past the parameter section's end (" + at(end) +
             ")");
    const std::string name = upper(b.text(pos + 2, n));
    for (char c : name)
      if (c < 0x20 || c > 0x7e)
        b.fail(at(pos + 2) +
               ": a group or parameter name with a non-printable character: not a "
               "parameter record (wrong parameter block?)");
    const int offset = b.i16(pos + 2 + n);
    const std::size_t content = pos + 4 + n;
    if (id < 0) {
      if (groups.contains(-id))
        b.fail(at(pos) + ": group id " + std::to_string(-id) + " is used twice ('" + groups[-id] +
               "', '" + name + "')");
      groups[-id] = name;
    } else {
      const std::string where = at(pos) + " (parameter " + name + ")";
      std::size_t values_end = content;
      C3dParameter p = read_parameter(b, content, end, where, values_end);
      reached = std::max(reached, values_end);
      params.push_back({id, {name, std::move(p)}});
    }
    reached = std::max(reached, content);
    if (offset == 0) break;  // the last record
    if (offset < 0)
      b.fail(at(pos + 2 + n) + ": a parameter record points backwards (" + std::to_string(offset) +
             ")");
    pos = pos + 2 + n + static_cast<std::size_t>(offset);
  }
  for (auto& [id, named] : params) {
    const auto g = groups.find(id);
    if (g == groups.end()) continue;  // a parameter of no group: unreachable by name
    f.parameters[g->second + ":" + named.first] = std::move(named.second);
  }
  return reached;
}

// A count stored as a 16-bit integer: files past 32767 store it unsigned. Anything else (a float
// parameter out of that range) is refused before it is converted.
std::size_t as_count(double v, const std::string& key, const Bytes& b) {
  if (!(v >= -32768 && v < 65536) || v != std::floor(v))
    b.fail("parameter " + key + " is " + std::to_string(v) + ", not a count of 0 to 65535");
  return static_cast<std::size_t>(v < 0 ? v + 65536 : v);
}

// The first value of a numeric parameter, or nullopt when absent or empty.
std::optional<double> scalar(const C3dFile& f, const std::string& key, const Bytes& b) {
  const C3dParameter* p = f.parameter(key);
  if (!p) return std::nullopt;
  if (p->numbers.empty()) {
    if (p->type == -1) b.fail("parameter " + key + " holds characters; a number was expected");
    return std::nullopt;
  }
  return p->numbers[0];
}

// `name`, then `name`2, `name`3, ... concatenated: a parameter holds at most 255 values per
// dimension, so files with more points or channels continue in LABELS2, SCALE2, ...
template <class T>
std::vector<T> continued(const C3dFile& f, const std::string& group, const std::string& name,
                         std::vector<T> C3dParameter::*values) {
  std::vector<T> out;
  for (int i = 1;; ++i) {
    const C3dParameter* p = f.parameter(group + ":" + name + (i == 1 ? "" : std::to_string(i)));
    if (!p) break;
    out.insert(out.end(), (p->*values).begin(), (p->*values).end());
  }
  return out;
}

std::vector<std::string> labels(const C3dFile& f, const std::string& group,
                                const std::string& name) {
  return continued(f, group, name, &C3dParameter::strings);
}

// A per-channel numeric parameter (ANALOG:SCALE, ANALOG:OFFSET and their continuations),
// `fallback` when absent. Writers that list fewer values than ANALOG:USED (c3d.org's EVaRT
// sample: 24 scales for 28 channels) leave the rest to the parameter's absent value, as ezc3d
// reads them; those channels go to `short_of` (0-based) for the warning and the plates.
std::vector<double> per_channel(const C3dFile& f, const std::string& name, std::size_t channels,
                                double fallback, const Bytes& b, std::set<std::size_t>& short_of) {
  if (!f.parameter("ANALOG:" + name)) return std::vector<double>(channels, fallback);
  std::vector<double> v = continued(f, "ANALOG", name, &C3dParameter::numbers);
  for (std::size_t c = v.size(); c < channels; ++c) short_of.insert(c);
  v.resize(std::max(v.size(), channels), fallback);
  for (std::size_t c = 0; c < channels; ++c)
    if (!std::isfinite(v[c]))
      b.fail("parameter ANALOG:" + name + " value " + std::to_string(c + 1) +
             " is not a finite number");
  return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(channels)};
}

struct ParameterSection {
  std::size_t first_block = 0, blocks = 0;
  std::size_t start = 0, declared_end = 0, end = 0;  // bytes: the records are read in [start, end)
  std::size_t header_data_block = 0;                 // header word 9
};

// Header byte 1 locates the parameter section; its fourth byte names the processor, which sets
// how every later number is read. The records run to the data section (header word 9) as ezc3d
// reads them, whatever block count the section's third byte declares: writers that miscount it
// either way are common, and the records' own offsets say where each one ends.
ParameterSection parameter_section(Bytes& b) {
  b.need(0, kBlock, "the header block");
  ParameterSection s;
  s.first_block = b.u8(0);
  if (b.u8(1) != 0x50)
    b.fail("byte 2 is " + std::to_string(b.u8(1)) +
           ", where a C3D file has 80 (0x50): not a C3D file");
  if (s.first_block < 2)
    b.fail("byte 1 puts the parameter section in block " + std::to_string(s.first_block) +
           "; block 1 is the header");
  const std::size_t pstart = (s.first_block - 1) * kBlock;
  b.need(pstart, 4, "the parameter section's first 4 bytes");
  const int processor = b.u8(pstart + 3);
  if (processor < 84 || processor > 86)
    b.fail(at(pstart + 3) + " (the processor type) is " + std::to_string(processor) +
           ", none of 84 (Intel), 85 (DEC) and 86 (MIPS): wrong parameter block?");
  b.set_processor(processor == 84   ? Processor::kIntel
                  : processor == 85 ? Processor::kDec
                                    : Processor::kMips);
  s.blocks = b.u8(pstart + 2);
  s.start = pstart + 4;
  s.declared_end = pstart + s.blocks * kBlock;
  s.header_data_block = static_cast<std::size_t>(b.u16(16));
  if (s.header_data_block > s.first_block)
    s.end = std::min((s.header_data_block - 1) * kBlock, b.size());
  else if (s.blocks == 0)
    b.fail(at(pstart + 2) + ": the parameter section has 0 blocks and the header's data start " +
           "(bytes 17-18, block " + std::to_string(s.header_data_block) + ") does not follow it");
  else
    s.end = std::min(s.declared_end, b.size());
  if (s.end < s.start + 2)
    b.fail("the parameter section (from " + at(pstart) + ") runs past the end of the file (" +
           std::to_string(b.size()) + " bytes): truncated?");
  return s;
}

// Where the frames are and how each is laid out.
struct DataLayout {
  std::size_t points = 0, analog_total = 0, channels = 0;  // analog_total: values per frame
  double scale = 1;  // POINT:SCALE; negative: the data are floats
  std::size_t start = 0;
  std::uint64_t frame_bytes = 0;
  bool floats() const { return scale < 0; }
  std::size_t width() const { return floats() ? 4 : 2; }
};

void warn(C3dFile& f, const std::string& code, const std::string& message) {
  f.warnings.push_back({code, "C3D file: " + message, ""});
}

// TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD: a frame number as two unsigned 16-bit words (low,
// high), which Vicon writes because the header's 16-bit frame numbers stop at 65535.
std::optional<std::uint64_t> trial_field(const C3dFile& f, const std::string& name) {
  const C3dParameter* p = f.parameter("TRIAL:" + name);
  if (!p || p->numbers.size() < 2) return std::nullopt;
  const auto word = [](double v) { return static_cast<std::uint64_t>(v < 0 ? v + 65536 : v); };
  if (!(p->numbers[0] >= -32768 && p->numbers[0] < 65536 && p->numbers[1] >= -32768 &&
        p->numbers[1] < 65536))
    return std::nullopt;
  return word(p->numbers[0]) + 65536 * word(p->numbers[1]);
}

// A count of frames and the first frame's number, and which part of the file says so.
struct FrameCount {
  std::uint64_t first = 1, frames = 0;
  std::string source;
};

// What the file says of its frames, most trusted first: TRIAL:ACTUAL_START/END_FIELD (Vicon's
// 32-bit frame numbers), POINT:LONG_FRAMES (Qualisys' float), POINT:FRAMES (integer or float), the
// header's first and last frame (16-bit, 1-based; a first frame of 0, which some writers put, is
// frame 1 with the count as ezc3d takes it).
std::vector<FrameCount> frame_counts(const Bytes& b, const C3dFile& f) {
  const int first = b.u16(6), last = b.u16(8);
  if (last < first)
    b.fail("the header's last frame (" + std::to_string(last) + ") is before its first (" +
           std::to_string(first) + ")");
  std::vector<FrameCount> out;
  const auto start = trial_field(f, "ACTUAL_START_FIELD"), end = trial_field(f, "ACTUAL_END_FIELD");
  if (start && end && *start >= 1 && *end >= *start)
    out.push_back({*start, *end - *start + 1,
                   "TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD (frames " + std::to_string(*start) +
                       " to " + std::to_string(*end) + ")"});
  const std::uint64_t header_first = first == 0 ? 1 : static_cast<std::uint64_t>(first);
  // Qualisys writes the count again as a float, POINT:LONG_FRAMES, which goes past 65535.
  if (const auto n = scalar(f, "POINT:LONG_FRAMES", b);
      n && *n >= 1 && *n <= 1e9 && *n == std::floor(*n))
    out.push_back({header_first, static_cast<std::uint64_t>(*n),
                   "POINT:LONG_FRAMES (" + std::to_string(static_cast<std::uint64_t>(*n)) + ")"});
  if (const auto n = scalar(f, "POINT:FRAMES", b)) {
    const double v = *n < 0 && f.parameter("POINT:FRAMES")->type == 2 ? *n + 65536 : *n;
    if (!(v >= 0 && v <= 1e9) || v != std::floor(v))
      b.fail("parameter POINT:FRAMES is " + std::to_string(*n) + ", not a count of frames");
    if (v > 0)
      out.push_back({header_first, static_cast<std::uint64_t>(v),
                     "POINT:FRAMES (" + std::to_string(static_cast<std::uint64_t>(v)) + ")"});
  }
  out.push_back({header_first, static_cast<std::uint64_t>(last - first) + 1,
                 "the header's frames " + std::to_string(first) + " to " + std::to_string(last) +
                     " (bytes 7-10)"});
  return out;
}

// A file that ends before the frames every count declares (an export cut short: ezc3d-testFiles'
// Optotrak.c3d declares 1149 frames and holds 29): its whole frames are read, and a warning
// names what is missing, since a lab wants the frames it has, flagged, rather than nothing.
void truncated_frames(const FrameCount& declared, std::uint64_t whole, std::size_t start,
                      std::uint64_t frame_bytes, const Bytes& b, C3dFile& f) {
  warn(f, "c3d_truncated",
       "the file (" + std::to_string(b.size()) + " bytes) ends inside frame " +
           std::to_string(declared.first + whole) + " of the " + std::to_string(declared.frames) +
           " frames " + declared.source + " declares (their data need bytes " +
           std::to_string(start) + " to " + std::to_string(start + frame_bytes * declared.frames) +
           "): truncated; its " + std::to_string(whole) + " whole frames (frames " +
           std::to_string(declared.first) + " to " + std::to_string(declared.first + whole - 1) +
           ") were read, the other " + std::to_string(declared.frames - whole) + " are missing");
  f.first_frame = static_cast<long>(declared.first);
  f.frames = static_cast<std::size_t>(whole);
}

// The most trusted count whose frames the data section holds (a writer's POINT:FRAMES one too
// many is not trusted over a header that fits); with none, the whole frames the file holds
// (truncated_frames), or the most trusted where not one frame is whole, which the caller then
// refuses as truncated. Where the choice is not the header's, a warning says so.
void frame_range(const Bytes& b, std::size_t start, std::uint64_t frame_bytes, C3dFile& f) {
  const std::vector<FrameCount> counts = frame_counts(b, f);
  const std::uint64_t room = b.size() > start ? b.size() - start : 0;
  const auto fits = [&](const FrameCount& c) {
    return frame_bytes == 0 ? c.frames <= 65536 : c.frames <= room / frame_bytes;
  };
  const auto chosen = std::find_if(counts.begin(), counts.end(), fits);
  const FrameCount& header = counts.back();
  if (chosen == counts.end() && frame_bytes > 0 && room >= frame_bytes) {
    truncated_frames(counts.front(), room / frame_bytes, start, frame_bytes, b, f);
    return;
  }
  const FrameCount& c = chosen == counts.end() ? counts.front() : *chosen;
  if (c.frames != header.frames || c.first != header.first)
    warn(f, "c3d_frame_count",
         std::to_string(c.frames) + " frames from frame " + std::to_string(c.first) + " read (" +
             c.source + "), where " + header.source + " count " + std::to_string(header.frames));
  else if (&c != &counts.front())
    warn(f, "c3d_frame_count",
         counts.front().source + " holds more frames than the data section (" +
             std::to_string(room / std::max<std::uint64_t>(frame_bytes, 1)) + "): " + c.source +
             " read");
  f.first_frame = static_cast<long>(c.first);
  f.frames = static_cast<std::size_t>(c.frames);
}

// Analog channels (ANALOG:USED) and samples per frame: ANALOG:RATE / POINT:RATE, as ezc3d takes
// them, where the parameters give them; the header's analog values per frame (word 3) only
// without ANALOG:RATE. A header that disagrees is warned about.
void analog_layout(const Bytes& b, DataLayout& d, C3dFile& f) {
  const std::size_t header_total = static_cast<std::size_t>(b.u16(4));
  d.channels =
      f.parameter("ANALOG:USED") ? as_count(*scalar(f, "ANALOG:USED", b), "ANALOG:USED", b) : 0;
  if (d.channels == 0) {
    if (header_total != 0)
      b.fail("the header (bytes 5-6) has " + std::to_string(header_total) +
             " analog values per frame but ANALOG:USED is 0 or absent");
    return;
  }
  const std::optional<double> rate = scalar(f, "ANALOG:RATE", b);
  const double ratio = rate && *rate > 0 ? *rate / f.point_rate_hz : 0;
  const bool whole =
      ratio >= 0.5 && ratio <= 65535 && std::abs(ratio - std::round(ratio)) <= 1e-3 * ratio;
  if (whole) {
    f.analog_per_frame = static_cast<std::size_t>(std::round(ratio));
  } else {
    const std::string why = ratio > 0 ? "ANALOG:RATE (" + std::to_string(*rate) +
                                            " Hz) is not a whole multiple of the frame rate (" +
                                            std::to_string(f.point_rate_hz) + " Hz), and "
                                      : "";
    if (header_total % d.channels != 0)
      b.fail(why + "the header's " + std::to_string(header_total) +
             " analog values per frame (bytes 5-6) are not a whole number of samples of the " +
             std::to_string(d.channels) + " channels of ANALOG:USED");
    f.analog_per_frame = header_total / d.channels;
    if (ratio > 0)
      warn(f, "c3d_analog_layout",
           why + "the header's " + std::to_string(f.analog_per_frame) +
               " samples per frame were read (the analog rate taken as that many frame rates)");
  }
  d.analog_total = d.channels * f.analog_per_frame;
  if (whole && d.analog_total != header_total)
    warn(f, "c3d_analog_layout",
         "the header has " + std::to_string(header_total) +
             " analog values per frame (bytes 5-6); ANALOG:USED (" + std::to_string(d.channels) +
             ") x ANALOG:RATE / POINT:RATE (" + std::to_string(f.analog_per_frame) +
             ") = " + std::to_string(d.analog_total) + " read");
  f.analog_rate_hz = f.point_rate_hz * static_cast<double>(f.analog_per_frame);
}

// The data section's first block: the header's (word 9), as ezc3d takes it; POINT:DATA_START
// where the header's is unusable. Either must lie after the last parameter record read.
std::size_t data_block(const Bytes& b, const ParameterSection& section, std::size_t reached,
                       C3dFile& f) {
  const std::size_t header = section.header_data_block;
  const std::optional<double> param = scalar(f, "POINT:DATA_START", b);
  const std::size_t from_param = param ? as_count(*param, "POINT:DATA_START", b) : 0;
  const auto usable = [&](std::size_t block) {
    return block > section.first_block && (block - 1) * kBlock >= reached;
  };
  std::size_t block = usable(header) ? header : from_param;
  if (!usable(block))
    b.fail("the data section starts in block " + std::to_string(block) +
           " (header bytes 17-18, POINT:DATA_START), inside the header or the parameters " +
           "(blocks 1 to " + std::to_string((reached + kBlock - 1) / kBlock) + ")");
  if (param && from_param != block)
    warn(f, "c3d_data_start",
         "POINT:DATA_START (block " + std::to_string(from_param) + ") and the header (bytes " +
             "17-18, block " + std::to_string(header) + ") disagree; block " +
             std::to_string(block) + " read");
  return block;
}

// Header words 2-12 and the parameters that repeat them (the parameters take precedence where
// both say a thing, as ezc3d has it): counts, rates and frames into `f`, and the data section's
// layout.
DataLayout data_layout(const Bytes& b, const ParameterSection& section, std::size_t reached,
                       C3dFile& f) {
  const std::size_t header_points = static_cast<std::size_t>(b.u16(2));
  const double header_scale = b.f32(12);
  const double header_rate = b.f32(20);
  DataLayout d;
  d.points = f.parameter("POINT:USED") ? as_count(*scalar(f, "POINT:USED", b), "POINT:USED", b)
                                       : header_points;
  if (d.points != header_points)
    b.fail("parameter POINT:USED is " + std::to_string(d.points) +
           " but the header (bytes 3-4) "
           "counts " +
           std::to_string(header_points) + " points");
  d.scale = scalar(f, "POINT:SCALE", b).value_or(header_scale);
  if (!std::isfinite(d.scale) || d.scale == 0)
    b.fail("the point scale (POINT:SCALE, header bytes 13-16) is " + std::to_string(d.scale) +
           ": not a finite, non-zero number");
  f.point_rate_hz = scalar(f, "POINT:RATE", b).value_or(header_rate);
  if (!(f.point_rate_hz > 0 && f.point_rate_hz <= 1e5))
    b.fail("the frame rate (POINT:RATE, header bytes 21-24) is " + std::to_string(f.point_rate_hz) +
           " Hz; expected more than 0 and at most 100000");
  analog_layout(b, d, f);
  d.frame_bytes = (std::uint64_t{d.points} * 4 + d.analog_total) * d.width();
  d.start = (data_block(b, section, reached, f) - 1) * kBlock;
  frame_range(b, d.start, d.frame_bytes, f);
  b.need(d.start, d.frame_bytes * f.frames,
         "the data section: " + std::to_string(f.frames) + " frames of " +
             std::to_string(d.points) + " points and " + std::to_string(d.analog_total) +
             " analog values");
  return d;
}

void read_labels(const DataLayout& d, C3dFile& f) {
  f.point_labels = labels(f, "POINT", "LABELS");
  f.point_labels.resize(d.points);
  if (const C3dParameter* u = f.parameter("POINT:UNITS"); u && !u->strings.empty())
    f.point_units = u->strings[0];
  f.analog_labels = labels(f, "ANALOG", "LABELS");
  f.analog_labels.resize(d.channels);
  f.analog_units = labels(f, "ANALOG", "UNITS");
  f.analog_units.resize(d.channels);
}

// How raw analog values become the channels' units.
struct AnalogScaling {
  std::vector<double> scale, offset;
  double gen_scale = 1;
  bool is_unsigned = false;
};

std::string channel_list(const C3dFile& f, const std::set<std::size_t>& channels) {
  std::string out;
  for (std::size_t c : channels)
    out += (out.empty() ? "" : ", ") + std::to_string(c + 1) + " ('" + f.analog_labels[c] + "')";
  return out;
}

// ANALOG:FORMAT UNSIGNED says the counts are unsigned. So does an offset beyond what a signed
// ADC of ANALOG:BITS (12 where absent) can hold, past 2^14: a 16-bit unsigned ADC's mid-scale
// (BTK's reading; c3d.org's 16bitanalog.c3d has no FORMAT and offsets 32767). Either way the
// offsets, a 16-bit integer parameter, are unsigned: its mid-scale 32768 is stored as -32768.
bool unsigned_counts(const Bytes& b, const C3dFile& f, const std::vector<double>& offset) {
  if (const C3dParameter* fmt = f.parameter("ANALOG:FORMAT"); fmt && !fmt->strings.empty())
    if (upper(fmt->strings[0]) == "UNSIGNED") return true;
  const double bits = scalar(f, "ANALOG:BITS", b).value_or(12);
  double largest = 0;
  for (double o : offset) largest = std::max(largest, std::abs(o));
  return bits < 16 && largest > std::exp2(std::max(bits, 14.0));
}

// Float data whose channel holds values above 32767 are not signed 16-bit counts: a negative
// offset there is an unsigned one (BTKData's Analysis.c3d: FORMAT SIGNED, BITS 16, offsets
// -32768 and every sample 32768.0, which reads 0 V as unsigned and 65536 V as signed).
std::set<std::size_t> unsigned_float_channels(const Bytes& b, const DataLayout& d,
                                              const std::vector<double>& offset, const C3dFile& f) {
  std::set<std::size_t> out;
  if (!d.floats()) return out;
  for (std::size_t c = 0; c < d.channels; ++c) {
    if (offset[c] >= 0) continue;
    for (std::size_t frame = 0; frame < f.frames && !out.contains(c); ++frame)
      for (std::size_t s = c; s < d.analog_total; s += d.channels)
        if (b.f32(d.start + frame * d.frame_bytes + (d.points * 4 + s) * 4) > 32767) {
          out.insert(c);
          break;
        }
  }
  return out;
}

AnalogScaling analog_scaling(const Bytes& b, const DataLayout& d, C3dFile& f) {
  AnalogScaling a;
  std::set<std::size_t> short_of;
  a.scale = per_channel(f, "SCALE", d.channels, 1.0, b, short_of);
  a.offset = per_channel(f, "OFFSET", d.channels, 0.0, b, short_of);
  if (!short_of.empty()) {
    f.channels_without_scale.assign(short_of.begin(), short_of.end());
    warn(f, "c3d_analog_scale",
         "ANALOG:SCALE or ANALOG:OFFSET lists fewer values than the " + std::to_string(d.channels) +
             " channels of ANALOG:USED: channel " + channel_list(f, short_of) +
             " read with scale 1 and offset 0, in raw counts; a force plate using one is not read");
  }
  a.gen_scale = scalar(f, "ANALOG:GEN_SCALE", b).value_or(1.0);
  if (!std::isfinite(a.gen_scale)) b.fail("parameter ANALOG:GEN_SCALE is not a finite number");
  a.is_unsigned = unsigned_counts(b, f, a.offset);
  const C3dParameter* fmt = f.parameter("ANALOG:FORMAT");
  const bool said = fmt && !fmt->strings.empty() && upper(fmt->strings[0]) == "UNSIGNED";
  if (a.is_unsigned && !said)
    warn(f, "c3d_analog_format",
         "ANALOG:OFFSET holds values beyond a signed ADC of ANALOG:BITS (12 where absent): the "
         "analog counts and offsets were read as 16-bit unsigned");
  std::set<std::size_t> float_unsigned;
  if (!a.is_unsigned) float_unsigned = unsigned_float_channels(b, d, a.offset, f);
  if (!float_unsigned.empty())
    warn(f, "c3d_analog_format",
         "channel " + channel_list(f, float_unsigned) +
             " holds values above 32767, which no signed 16-bit count reaches: its negative "
             "ANALOG:OFFSET was read as unsigned (plus 65536)");
  for (std::size_t c = 0; c < d.channels; ++c)
    if ((a.is_unsigned || float_unsigned.contains(c)) && a.offset[c] < 0) a.offset[c] += 65536;
  return a;
}

void read_frames(const Bytes& b, const DataLayout& d, const AnalogScaling& analog, C3dFile& f) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool floats = d.floats();
  const std::size_t width = d.width();
  f.points.reserve(d.points * f.frames);
  f.analogs.reserve(d.analog_total * f.frames);
  const auto value = [&](std::size_t pos) { return floats ? b.f32(pos) : b.i16(pos); };
  for (std::size_t frame = 0; frame < f.frames; ++frame) {
    std::size_t pos = d.start + frame * d.frame_bytes;
    for (std::size_t p = 0; p < d.points; ++p, pos += 4 * width) {
      const double residual = value(pos + 3 * width);
      std::array<double, 3> xyz{};
      for (int k = 0; k < 3; ++k) xyz[k] = value(pos + k * width) * (floats ? 1.0 : d.scale);
      const bool finite = std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]);
      // Invalid: a negative residual (the C3D convention) or all zeros (what several writers put
      // in a gap); a real marker exactly on the lab's origin is not a case to keep.
      if (!(residual >= 0) || !finite || (xyz[0] == 0 && xyz[1] == 0 && xyz[2] == 0))
        xyz = {nan, nan, nan};
      f.points.push_back(xyz);
    }
    for (std::size_t s = 0; s < d.analog_total; ++s, pos += width) {
      const std::size_t c = s % d.channels;
      const double raw = floats ? b.f32(pos) : analog.is_unsigned ? b.u16(pos) : b.i16(pos);
      f.analogs.push_back((raw - analog.offset[c]) * analog.scale[c] * analog.gen_scale);
    }
  }
}
}  // namespace

const C3dParameter* C3dFile::parameter(const std::string& group_colon_name) const {
  const auto it = parameters.find(group_colon_name);
  return it == parameters.end() ? nullptr : &it->second;
}

C3dFile read_c3d(std::string_view bytes, const std::string& field) {
  Bytes b(bytes, field);
  const ParameterSection section = parameter_section(b);
  C3dFile f;
  const std::size_t reached = read_parameters(b, section.start, section.end, f);
  if (reached > section.declared_end)
    warn(f, "c3d_parameter_blocks",
         "the parameter records run to " + at(reached) + ", past the " +
             std::to_string(section.blocks) + " blocks the section's third byte declares; read " +
             "to their end");
  const DataLayout layout = data_layout(b, section, reached, f);
  if (section.declared_end > layout.start)
    warn(f, "c3d_parameter_blocks",
         "the section's third byte declares " + std::to_string(section.blocks) +
             " parameter blocks, past the data section's start at " + at(layout.start) +
             "; the parameters were read to the data");
  read_labels(layout, f);
  read_frames(b, layout, analog_scaling(b, layout, f), f);
  for (Warning& w : f.warnings) w.field = field;
  return f;
}

}  // namespace og::api
