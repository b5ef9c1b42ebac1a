/* The C entry point of og_cmaes, the module that holds pagmo's CMA-ES (core/cmaes_box_search.cpp).
   core/window_fit.cpp loads it with dlopen only when a fit asks for cmaes, so that a process that
   does not pays nothing for libpagmo's start-up (docs/fit_windows.md). C types only: no exception
   and no C++ object crosses it. */
#ifndef ORTHOGAIT_CMAES_BOX_SEARCH_H
#define ORTHOGAIT_CMAES_BOX_SEARCH_H

#ifdef __cplusplus
extern "C" {
#endif

/* The cost at x (n variables) into *cost; a non-zero return stops the search (the caller keeps
   why). */
typedef int (*og_cmaes_cost_fn)(const double* x, unsigned n, void* context, double* cost);

/* A CMA-ES search over the box [lo, hi] from x, whose cost is x_cost. Its first population is
   `population` copies of x. generations: CMA-ES's generations in all. sigma0: the first step as a
   fraction of each variable's box width. ftol <= 0: one run stopped by xtol; ftol > 0: runs of
   chunk generations with the adaptation carried over, stopped once a run after the first
   min_chunks - 1 improves the best cost by less than ftol. */
struct og_cmaes_search {
  og_cmaes_cost_fn cost;
  void* context;
  unsigned n;
  const double* lo;
  const double* hi;
  double* x; /* in: the start; out: the best point */
  double x_cost;
  unsigned population, generations, seed;
  double sigma0, xtol, ftol;
  unsigned chunk, min_chunks;
};

/* Where the search ended: the cost at its best point and whether it stopped before its
   generations (xtol or ftol); error holds pagmo's message where it returns 2. */
struct og_cmaes_end {
  double cost;
  int stopped;
  char error[256];
};

/* 0: searched; 1: the cost function stopped it (end not set); 2: pagmo failed (end->error). */
int og_cmaes_box_search(const struct og_cmaes_search* search, struct og_cmaes_end* end);
typedef int (*og_cmaes_box_search_fn)(const struct og_cmaes_search*, struct og_cmaes_end*);

#ifdef __cplusplus
}
#endif

#endif
