// orthogait-serve: the web service (`orthogait serve` runs it), flags as `orthogait serve --help`.
#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include "server/log.hpp"
#include "server/service.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << og::server::serve_usage();
    return 0;
  }
  og::server::ServeOptions o;
  if (const auto err = og::server::parse_serve_options(args, o)) {
    // A log line like the service's others (its format as far as the flags could be read); the
    // usage only for a person at a terminal.
    og::server::set_log_format(o.log_format);
    og::server::log_event(stderr, "error", "invalid_flags", *err + " (orthogait serve --help)");
    if (isatty(fileno(stderr)) == 1) std::cerr << og::server::serve_usage();
    return 2;
  }
  return og::server::serve(o);
}
