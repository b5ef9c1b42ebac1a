#include "commands.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>

#include "api/json_mapping.hpp"
#include "api/pipeline.hpp"
#include "api/summary.hpp"
#include "api/validation.hpp"
#include "server/service.hpp"

namespace og::cli {
namespace {

int fail(const api::RequestError& e) {
  std::cerr << api::error_json(e).dump() << "\n";
  return 2;
}

// A flag's number within [lo, hi], refused with the same error as the same field in a request.
double flag_value(const std::string& text, const std::string& field, double lo, double hi) {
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
    std::cout << api::to_json(api::analyze(api::parse_request(body))).dump() << "\n";
  } catch (const api::RequestError& e) {
    return fail(e);
  }
  return 0;
}

int validate(const std::vector<std::string>& args) {
  double cutoff_hz = 6.0;
  try {
    if (args.size() == 2 && args[0] == "--cutoff-hz")
      cutoff_hz = flag_value(args[1], "cutoff_hz", 1, 30);  // as options.filter_cutoff_hz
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
      // The ranges of subject.height_m and subject.mass_kg in a request (api/json_mapping.cpp).
      if (args[i] == "--height-m")
        req.subject.height_m = flag_value(args[i + 1], "subject.height_m", 0.5, 2.5);
      else if (args[i] == "--mass-kg")
        req.subject.mass_kg = flag_value(args[i + 1], "subject.mass_kg", 10, 300);
      else
        return fail({"invalid_flag", "", "unknown flag " + args[i]});
    }
    std::cout << api::human_summary(api::analyze(req));
  } catch (const api::RequestError& e) {
    return fail(e);
  }
  return 0;
}

int serve(const std::vector<std::string>& args) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << server::serve_usage();
    return 0;
  }
  server::ServeOptions o;
  if (const auto err = server::parse_serve_options(args, o)) {
    std::cerr << *err << "\n" << server::serve_usage();
    return 2;
  }
  return server::serve(o);
}

}  // namespace og::cli
