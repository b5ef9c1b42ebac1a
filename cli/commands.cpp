#include "commands.hpp"

#include <unistd.h>

#include <climits>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>

#include "analysis/names.hpp"
#include "analysis/pipeline.hpp"
#include "analysis/summary.hpp"
#include "api/request_json.hpp"
#include "formats/base64.hpp"
#include "api/response_json.hpp"
#include "formats/csv_export.hpp"
#include "formats/registry.hpp"
#include "formats/sto_export.hpp"
#include "server/cpu_quota.hpp"
#include "validation/recordings.hpp"

namespace og::cli {
namespace {

int fail(const api::RequestError& e) {
  std::cerr << api::error_json(e).dump() << "\n";
  return 2;
}

// A flag's number within [lo, hi], refused with the same error as the same field in a request.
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

// One analysis per process: its fit may use every CPU this process may run on (the fit's
// intervals are independent and give the same result on any number of threads).
api::AnalysisControl control() {
  api::AnalysisControl c;
  c.threads = server::default_compute_threads();
  return c;
}

}  // namespace

int analyze(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), {});
  } else {
    std::ifstream f(path, std::ios::binary);
    if (!f) return fail({"unreadable_file", "", "cannot read '" + path + "'"});
    text.assign(std::istreambuf_iterator<char>(f), {});
  }
  const auto body = nlohmann::json::parse(text, nullptr, false);
  if (body.is_discarded()) return fail({"malformed_json", "", "the request is not valid JSON"});
  try {
    std::cout << api::to_json(api::analyze(api::parse_request(body), control())).dump() << "\n";
  } catch (const api::RequestError& e) {
    return fail(e);
  }
  return 0;
}

namespace {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The flags of `analyze --mot FILE ...` as the request a client would send: the same parser then
// checks them, with the same errors naming the same fields. A binary file's bytes go beside the
// request (files), not base64 inside it.
struct FileFlags {
  nlohmann::json request = {{"subject", nlohmann::json::object()}};
  api::RequestFiles files;
  std::string format = "json";
};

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

std::optional<api::RequestError> read_file_flags(const std::vector<std::string>& args,
                                                 FileFlags& out) {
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
    } else if (flag == "--format") {
      if (value != "json" && value != "sto" && value != "external_loads_sto" && value != "csv")
        return api::RequestError("invalid_flag", "",
                                 "--format must be json, sto, external_loads_sto or csv");
      out.format = value;
    } else {
      return api::RequestError("invalid_flag", "", "unknown flag " + flag);
    }
  }
  for (const char* key : {"height_m", "mass_kg"})
    if (!req["subject"].contains(key))
      return api::RequestError(
          "missing_field", std::string("subject.") + key,
          std::string("--") + (key[0] == 'h' ? "height-m" : "mass-kg") + " is required");
  return std::nullopt;
}

}  // namespace

int analyze_files(const std::vector<std::string>& args) {
  FileFlags flags;
  try {
    if (const auto e = read_file_flags(args, flags)) return fail(*e);
    const api::AnalysisResult r =
        api::analyze(api::parse_request(flags.request, flags.files), control());
    if (flags.format == "sto")
      std::cout << api::inverse_dynamics_sto(r);
    else if (flags.format == "external_loads_sto")
      std::cout << api::external_loads_sto(r);
    else if (flags.format == "csv")
      std::cout << api::result_csv(r);
    else
      std::cout << api::to_json(r).dump() << "\n";
  } catch (const api::RequestError& e) {
    return fail(e);
  }
  return 0;
}

int validate(const std::vector<std::string>& args) {
  double cutoff_hz = 6.0;
  try {
    if (args.size() == 2 && args[0] == "--cutoff-hz")
      cutoff_hz = flag_value(args[1], "cutoff_hz", {1, 30});  // as options.filter_cutoff_hz
    else if (!args.empty())
      return fail({"invalid_flag", "", "usage: orthogait validate [--cutoff-hz F]"});
  } catch (const api::RequestError& e) {
    return fail(e);
  }
  std::cout << api::to_json(api::validate(cutoff_hz), api::support_validation(cutoff_hz)).dump(1)
            << "\n";
  return 0;
}

int summary(const std::vector<std::string>& args) {
  // The request is built directly, as parse_request would from {"subject": {...}}.
  api::AnalysisRequest req;
  req.subject.height_m = 1.65;
  req.subject.mass_kg = 65.0;
  try {
    for (std::size_t i = 0; i < args.size(); i += 2) {
      if (i + 1 >= args.size()) return fail({"invalid_flag", "", args[i] + " needs a value"});
      if (args[i] == "--height-m")
        req.subject.height_m = flag_value(args[i + 1], "subject.height_m", api::kHeightBoundsM);
      else if (args[i] == "--mass-kg")
        req.subject.mass_kg = flag_value(args[i + 1], "subject.mass_kg", api::kMassBoundsKg);
      else
        return fail({"invalid_flag", "", "unknown flag " + args[i]});
    }
    std::cout << api::human_summary(api::analyze(req, control()));
  } catch (const api::RequestError& e) {
    return fail(e);
  }
  return 0;
}

int serve(const std::vector<std::string>& args) {
  // The service is its own binary beside this one, so that a command-line analysis does not load
  // (and relocate) the HTTP, TLS and Redis libraries only the service uses.
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  std::string path = len > 0 ? std::string(self, static_cast<std::size_t>(len)) : "";
  path = path.substr(0, path.rfind('/') + 1) + "orthogait-serve";
  std::vector<char*> argv{path.data()};
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(path.c_str(), argv.data());
  std::cerr << "orthogait serve: cannot run " << path << ": " << std::strerror(errno) << "\n";
  return 2;
}

}  // namespace og::cli
