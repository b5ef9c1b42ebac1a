// orthogait-serve: the web service (`orthogait serve` runs it), flags as `orthogait serve --help`.
#include <iostream>
#include <string>
#include <vector>

#include "server/service.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << og::server::serve_usage();
    return 0;
  }
  og::server::ServeOptions o;
  if (const auto err = og::server::parse_serve_options(args, o)) {
    std::cerr << *err << "\n" << og::server::serve_usage();
    return 2;
  }
  return og::server::serve(o);
}
