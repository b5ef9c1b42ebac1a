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
#include "api/corpus_json.hpp"
#include "api/request_json.hpp"
#include "api/response_json.hpp"
#include "file_flags.hpp"
#include "formats/exports.hpp"
#include "formats/registry.hpp"
#include "server/cpu_quota.hpp"
#include "validation/recordings.hpp"

namespace og::cli {
namespace {

int fail(const api::RequestError& e) {
  std::cerr << api::error_json(e).dump() << "\n";
  return 2;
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

int analyze_files(const std::vector<std::string>& args) {
  FileFlags flags;
  try {
    if (const auto e = read_file_flags(args, flags)) return fail(*e);
    const api::AnalysisResult r =
        api::analyze(api::parse_request(flags.request, flags.files), control());
    if (flags.format)
      std::cout << api::render_export(flags.format->kind, r);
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
  nlohmann::json out = api::to_json(api::validate(cutoff_hz), api::support_validation(cutoff_hz));
  out["corpus"] = api::corpus_json();  // at the analysis's own 6 Hz, as the table is derived
  std::cout << out.dump(1) << "\n";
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
