// pagmo's CMA-ES over a box, behind the C entry point of core/cmaes_box_search.h: the only file
// that includes pagmo, built as the og_cmaes module (CMakeLists.txt) so that libpagmo is loaded
// only by a process that asks for cmaes.
#include "cmaes_box_search.h"

#include <cstdio>
#include <exception>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <utility>

namespace {

// Thrown through pagmo where the cost function asks to stop; caught at the entry point.
struct Stopped {};

// pagmo's user-defined problem: the caller's cost over the box.
struct BoxProblem {
  const og_cmaes_search* s = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& v) const {
    double cost = 0;
    if (s->cost(v.data(), static_cast<unsigned>(v.size()), s->context, &cost) != 0) throw Stopped{};
    return {cost};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(s->lo, s->lo + s->n), pagmo::vector_double(s->hi, s->hi + s->n)};
  }
};

og_cmaes_end search(const og_cmaes_search& s) {
  pagmo::problem prob{BoxProblem{&s}};
  pagmo::population pop{prob, 0u, s.seed};
  const pagmo::vector_double x(s.x, s.x + s.n);
  for (unsigned l = 0; l < s.population; ++l) pop.push_back(x, {s.x_cost});
  og_cmaes_end end{};
  if (s.ftol <= 0) {
    const auto before = pop.get_problem().get_fevals();
    pagmo::cmaes algo(s.generations, -1, -1, -1, -1, s.sigma0, 0.0, s.xtol, false, true, s.seed);
    pop = algo.evolve(pop);
    const auto evaluated = pop.get_problem().get_fevals() - before;
    end.cost = pop.champion_f()[0];
    end.stopped = evaluated < static_cast<unsigned long long>(s.generations) * s.population;
  } else {
    pagmo::cmaes algo(s.chunk, -1, -1, -1, -1, s.sigma0, 0.0, 0.0, true, true, s.seed);
    double best = pop.champion_f()[0];
    end.cost = best;
    for (unsigned g = 0; g < s.generations; g += s.chunk) {
      pop = algo.evolve(pop);
      end.cost = pop.champion_f()[0];
      if (g >= (s.min_chunks - 1) * s.chunk && best - end.cost < s.ftol) {
        end.stopped = 1;
        break;
      }
      best = end.cost;
    }
  }
  const auto& champion = pop.champion_x();
  for (unsigned c = 0; c < s.n; ++c) s.x[c] = champion[c];
  return end;
}

}  // namespace

extern "C" int og_cmaes_box_search(const og_cmaes_search* s, og_cmaes_end* end) {
  try {
    *end = search(*s);
    return 0;
  } catch (const Stopped&) {
    return 1;
  } catch (const std::exception& e) {
    std::snprintf(end->error, sizeof end->error, "%s", e.what());
    return 2;
  }
}
