#pragma once
// og_cmaes, the module that holds pagmo's CMA-ES (core/cmaes_box_search.h), loaded on the first
// call: pagmo's shared libraries cost 60-100 ms of start-up, which only a fit that asks for cmaes
// should pay (docs/fit_windows.md).
#include <string>

#include "cmaes_box_search.h"

namespace og {

struct CmaesModule {
  og_cmaes_box_search_fn search = nullptr;  // null where it is not there
  std::string why_not;                      // then why: no pagmo in this build, or dlopen's error
};

// Loaded once per process (thread-safe) from the executable's own folder, else from
// ../lib/orthogait beside it (the image's place, Dockerfile).
const CmaesModule& cmaes_module();

}  // namespace og
