#pragma once
// The subcommands of `orthogait`, each returning the process exit status (0 ok, 2 refused).
#include <string>
#include <vector>

namespace og::cli {

int analyze(const std::string& path);  // REQUEST.json or "-": the response JSON on stdout
// --mot FILE [--grf FILE] --height-m H --mass-kg M [--convention C] [--fit METHOD]
// [--format json|sto|external_loads_sto|csv]: files in, the chosen file out, no JSON to write.
int analyze_files(const std::vector<std::string>& args);
int validate(const std::vector<std::string>& args);  // [--cutoff-hz F]
int summary(const std::vector<std::string>& args);   // [--height-m H] [--mass-kg M]
int serve(const std::vector<std::string>& args);     // the web service's flags

}  // namespace og::cli
