// pagmo is loaded only when a fit asks for cmaes (core/cmaes_module.hpp): a process that has not
// asked has no libpagmo mapped, and asking maps it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "core/moment_fit.hpp"

namespace {

bool mapped(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find(library) != std::string::npos) return true;
  return false;
}

// In a fresh process (gtest's threadsafe death test re-executes this binary for this test alone,
// so that no earlier test has asked for cmaes): exit 0 where libpagmo is not mapped until
// cmaes_available() asks for it and is mapped after (where this build has pagmo).
[[noreturn]] void check_the_load() {
  if (mapped("libpagmo") || mapped("libog_cmaes")) std::exit(1);
  if (og::cmaes_available() && !(mapped("libog_cmaes") && mapped("libpagmo"))) std::exit(2);
  std::exit(0);
}

}  // namespace

TEST(CmaesModule, PagmoIsMappedOnlyOnceAFitAsksForCmaes) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(check_the_load(), testing::ExitedWithCode(0), "")
      << "exit 1: libpagmo mapped before cmaes was asked for; 2: not mapped after";
}
