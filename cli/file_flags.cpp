#include "file_flags.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

#include "analysis/names.hpp"
#include "formats/base64.hpp"
#include "formats/registry.hpp"

namespace og::cli {

namespace {

// A flag's value as the request takes it: a number where the whole text is one, else the text.
nlohmann::json number_or_text(const std::string& text) {
  std::size_t used = 0;
  try {
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  return text;
}

}  // namespace

double flag_value(const std::string& text, const std::string& field, api::Bounds bounds) {
  const double lo = bounds.lo, hi = bounds.hi;
  const auto refuse = [&] {
    std::ostringstream message;
    message << "'" << field << "' must be between " << lo << " and " << hi;
    return api::RequestError("invalid_value", field, message.str());
  };
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw refuse();
  }
  if (used != text.size() || !(v >= lo && v <= hi)) throw refuse();
  return v;
}

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(f), {});
}

namespace {

// --format's value: "json" or an export's cli_format (analysis/report's list).
std::optional<const api::ExportFile*> export_format(const std::string& value) {
  if (value == "json") return nullptr;
  for (const api::ExportFile& f : api::export_files())
    if (value == f.cli_format) return &f;
  return std::nullopt;
}

// "--format must be json, sto, external_loads_sto or csv", from the list.
std::string export_formats_message() {
  std::string out = "--format must be json";
  const auto& files = api::export_files();
  for (std::size_t i = 0; i < files.size(); ++i)
    out.append(i + 1 == files.size() ? " or " : ", ").append(files[i].cli_format);
  return out;
}

// The extensions of the formats `chosen` is true of, as a message lists them: ".csv, .mot".
std::string extensions_of(bool (*chosen)(const api::FileFormat&)) {
  std::string out;
  for (const auto& f : api::file_formats())
    if (chosen(f))
      for (const auto& ext : f.extensions) out += (out.empty() ? "." : ", .") + ext;
  return out;
}

// --kinematics FILE: its format from its extension (formats/registry).
std::optional<api::RequestError> kinematics_file_flag(const std::string& path,
                                                      const std::string& ext, std::string content,
                                                      FileFlags& out) {
  const api::FileFormat* f = api::format_for_extension(ext);
  if (!f || !f->holds_kinematics())
    return api::RequestError(
        "invalid_flag", "kinematics.format",
        "--kinematics takes a file whose extension names its format: " +
            extensions_of([](const api::FileFormat& x) { return x.holds_kinematics(); }) + " ('" +
            path + "')");
  out.request["kinematics"]["format"] = f->name;
  if (f->content == api::FileContent::kBinary)
    out.files.kinematics_bytes = std::move(content);
  else
    out.request["kinematics"]["text"] = std::move(content);
  return std::nullopt;
}

// --grf FILE: a force-plate file, or (a C3D trial) the plates of the --kinematics file itself.
std::optional<api::RequestError> grf_file_flag(const std::string& path, const std::string& ext,
                                               std::string content,
                                               const std::string& kinematics_path, FileFlags& out) {
  const api::FileFormat* f = api::format_for_extension(ext);
  if (f && f->grf_from_kinematics) {
    if (path != kinematics_path)
      return api::RequestError("invalid_flag", "grf.format",
                               "--grf with a ." + ext + " takes the force plates of the " +
                                   "--kinematics " + api::upper_case_name(*f) +
                                   " trial: give that same file, after --kinematics");
    out.request["grf"] = {{"format", f->name}};
    return std::nullopt;
  }
  if (!f || !f->read_grf)
    return api::RequestError(
        "invalid_flag", "grf.format",
        "--grf takes a force-plate file whose extension names its format: " +
            extensions_of([](const api::FileFormat& x) { return x.holds_grf(); }) + " ('" + path +
            "')");
  out.request["grf"]["format"] = f->name;
  out.request["grf"]["text"] = std::move(content);
  return std::nullopt;
}

}  // namespace

std::optional<api::RequestError> read_file_flags(const std::vector<std::string>& args,
                                                 FileFlags& out, bool subject_required) {
  nlohmann::json& req = out.request;
  std::string kinematics_path;  // a --kinematics file, whose plates --grf may name
  for (std::size_t i = 0; i < args.size(); i += 2) {
    const std::string& flag = args[i];
    if (i + 1 >= args.size()) return api::RequestError("invalid_flag", "", flag + " needs a value");
    const std::string& value = args[i + 1];
    const auto file = [&](const char* field) -> std::optional<api::RequestError> {
      auto content = read_file(value);
      if (!content)
        return api::RequestError("unreadable_file", field, "cannot read '" + value + "'");
      const std::string ext = value.substr(value.find_last_of('.') + 1);
      if (std::string(field) == "grf.text")
        return grf_file_flag(value, ext, std::move(*content), kinematics_path, out);
      kinematics_path = value;
      return kinematics_file_flag(value, ext, std::move(*content), out);
    };
    if (flag == "--mot" || flag == "--kinematics") {
      if (auto e = file("kinematics.text")) return e;
    } else if (flag == "--grf") {
      if (auto e = file("grf.text")) return e;
    } else if (flag == "--osim") {
      const auto text = read_file(value);
      if (!text)
        return api::RequestError("unreadable_file", "model.text", "cannot read '" + value + "'");
      req["model"] = {{"format", "osim"}, {"text", *text}};
    } else if (flag == "--static") {
      const auto text = read_file(value);
      if (!text)
        return api::RequestError("unreadable_file", "static", "cannot read '" + value + "'");
      if (value.size() > 4 && value.substr(value.size() - 4) == ".c3d")
        req["static"] = {{"format", "c3d"}, {"data_base64", api::encode_base64(*text)}};
      else
        req["static"] = {{"format", "trc"}, {"text", *text}};
    } else if (flag == "--height-m") {
      req["subject"]["height_m"] = flag_value(value, "subject.height_m", api::kHeightBoundsM);
    } else if (flag == "--mass-kg") {
      req["subject"]["mass_kg"] = flag_value(value, "subject.mass_kg", api::kMassBoundsKg);
    } else if (flag == "--convention") {
      req["kinematics"]["convention"] = value;
    } else if (flag == "--fit") {
      req["options"]["fit"]["method"] = value;
    } else if (flag == "--plate-filter-cutoff-hz") {
      req["options"]["plate_filter_cutoff_hz"] = number_or_text(value);  // the request checks it
    } else if (flag == "--processing") {
      req["options"]["processing"] = value;  // the request checks it
    } else if (flag == "--format") {
      const auto format = export_format(value);
      if (!format) return api::RequestError("invalid_flag", "", export_formats_message());
      out.format = *format;
    } else {
      return api::RequestError("invalid_flag", "", "unknown flag " + flag);
    }
  }
  // A C3D trial may give the subject itself (PROCESSING, SUBJECT): the request says if it does not.
  const bool c3d = req.contains("kinematics") && req["kinematics"].value("format", "") == "c3d";
  for (const char* key : {"height_m", "mass_kg"})
    if (subject_required && !c3d && !req["subject"].contains(key))
      return api::RequestError(
          "missing_field", std::string("subject.") + key,
          std::string("--") + (key[0] == 'h' ? "height-m" : "mass-kg") + " is required");
  return std::nullopt;
}

}  // namespace og::cli
