#pragma once
// The one table of the file formats OpenSim labs and gait labs send (docs/formats.md): each
// format's name (the request's kinematics.format or grf.format), its file extensions, whether the
// file is text (kinematics.text, grf.text) or binary (kinematics.data_base64), what it holds
// (kinematics, force plates) and its readers. The request's JSON mapping, the command line and
// the page (through GET /api/v1/formats) all decide a format here, so they cannot drift apart.
// A new format is its reader, one row in registry.cpp and its test.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/types.hpp"
#include "c3d_file.hpp"
#include "c3d_input.hpp"
#include "opensim_convention.hpp"

namespace og::api {

enum class FileContent { kText, kBinary };

// What a kinematics reader is given beside the file.
struct KinematicsReadOptions {
  std::string field;                            // the request field that held the file
  std::optional<double> stride_time_s;          // with FileFormat::takes_stride_time
  std::optional<OpenSimConvention> convention;  // with FileFormat::takes_convention
  SubjectMeasurements measurements;  // the request's subject.measurements_m (marker trials)
};

// A C3D trial, kept while the request is read: its force plates are grf.format c3d's.
struct C3dTrial {
  C3dFile file;
  LabAxes axes;
  FeetSpans feet;  // where its feet are, for its plates' zero offsets
};

struct KinematicsFile {
  KinematicsInput kinematics;
  std::optional<C3dTrial> c3d;  // the trial, when the file was a C3D one
};

using KinematicsReader = KinematicsFile (*)(std::string_view content,
                                            const KinematicsReadOptions& options);
using GrfReader = PlateGrfInput (*)(std::string_view text);

struct FileFormat {
  const char* name;
  std::vector<std::string> extensions;  // lower case, without the dot
  FileContent content;
  const char* description;
  KinematicsReader read_kinematics = nullptr;  // null: the format holds no kinematics
  GrfReader read_grf = nullptr;                // a force-plate file of its own (grf.text)
  bool grf_from_kinematics = false;  // grf.format names the kinematics file's own plates (C3D)
  bool takes_stride_time = false;    // kinematics.stride_time_s: a percent_gait_cycle column
  bool takes_convention = false;     // kinematics.convention: an OpenSim model family
  const char* alias_of = nullptr;    // the same format under another name (.sto is a .mot)

  bool holds_kinematics() const { return read_kinematics != nullptr; }
  bool holds_grf() const { return read_grf != nullptr || grf_from_kinematics; }
};

// Every format, in the order messages and GET /api/v1/formats list them (the file formats
// after the array forms in the kinematics.format message: trc, c3d, csv or mot (or sto)).
const std::vector<FileFormat>& file_formats();
// The format of that name, or null.
const FileFormat* find_format(std::string_view name);
// The format a file's extension (without the dot, any case) names, or null.
const FileFormat* format_for_extension(std::string_view extension);
// The file's kinematics; `content` is the file's text or its bytes (FileFormat::content). Errors
// are RequestErrors naming options.field. `format` must hold kinematics.
KinematicsFile read_kinematics(const FileFormat& format, std::string_view content,
                               const KinematicsReadOptions& options);
// The name as a sentence writes a file of it: "C3D".
std::string upper_case_name(const FileFormat& format);
// The names of the formats `chosen` is true of, in the table's order.
std::vector<std::string> format_name_list(bool (*chosen)(const FileFormat&));
// Names as a message lists them: "mot, sto or c3d".
std::string or_list(const std::vector<std::string>& names);
// The formats `chosen` is true of as a message lists them, aliases last in parentheses:
// "trc, c3d, csv or mot (or sto)".
std::string format_names(bool (*chosen)(const FileFormat&));

}  // namespace og::api
