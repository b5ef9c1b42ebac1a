// orthogait: the command line. `analyze FILE|-` prints the response JSON; `validate` prints the
// validation figures; `summary` runs the default analysis and prints a short human summary;
// `serve` runs the web service.
#include <iostream>
#include <string>
#include <vector>

#include "batch.hpp"
#include "commands.hpp"

namespace {

constexpr const char* kUsage =
    "usage: orthogait analyze REQUEST.json|-   analysis as JSON on stdout\n"
    "       orthogait analyze --mot FILE [--grf FILE] --height-m H --mass-kg M\n"
    "                 [--convention gait2392|rajagopal] [--fit none|local|hybrid|ga]\n"
    "                 [--plate-filter-cutoff-hz HZ|none]  (the plates' own low-pass)\n"
    "                 [--processing auto|default|plug_in_gait]  (a lab software's processing)\n"
    "                 [--format json|sto|external_loads_sto|csv]   gait-lab files in, one out\n"
    "                 (--kinematics FILE takes a .csv, .trc or .c3d too; --grf with that\n"
    "                 same .c3d uses its force plates; --osim FILE: the lab's scaled\n"
    "                 OpenSim model; --static FILE: a static .trc or .c3d trial; a .c3d\n"
    "                 whose PROCESSING or SUBJECT gives them needs no --height-m/--mass-kg)\n"
    "       orthogait analyze --out DIR [--threads N] [--progress auto|bar|lines|none]\n"
    "                 [--exports LIST|none] [--no-c3d-plates] [--height-m H --mass-kg M ...]\n"
    "                 FILE|FOLDER...   many trials: DIR/summary.csv and each trial's files\n"
    "       orthogait validate [--cutoff-hz F]  validation figures as JSON\n"
    "       orthogait summary [--height-m H] [--mass-kg M]   default analysis, in words\n"
    "       orthogait serve [flags]            the web service (orthogait serve --help)\n"
    "       orthogait --help | --version\n";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const std::string cmd = args.empty() ? "" : args[0];
  const std::vector<std::string> rest(args.begin() + (args.empty() ? 0 : 1), args.end());
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (cmd == "--version") {
    std::cout << "orthogait " << ORTHOGAIT_VERSION << "\n";
    return 0;
  }
  if (cmd == "analyze" && og::cli::is_batch(rest)) return og::cli::analyze_batch(rest);
  if (cmd == "analyze" && rest.size() == 1) return og::cli::analyze(rest[0]);
  if (cmd == "analyze" && !rest.empty() && rest[0].rfind("--", 0) == 0)
    return og::cli::analyze_files(rest);
  if (cmd == "validate") return og::cli::validate(rest);
  if (cmd == "summary") return og::cli::summary(rest);
  if (cmd == "serve") return og::cli::serve(rest);
  std::cerr << kUsage;
  return 2;
}
