#pragma once
// The chain's link count as a compile-time constant for the hot passes (kinematics, mass matrix,
// bias forces, the factorisation), so that their loops over the links unroll: with a run-time
// trip count of six or seven, loop control was much of a pass's time (docs/performance.md).
#include <stdexcept>
#include <type_traits>

namespace og {

// Calls f(std::integral_constant<int, N>{}) with N = n, the link count of a chain build_chain
// makes: 6 (paper6) or 7 (foot7).
template <class F>
decltype(auto) with_link_count(int n, F&& f) {
  switch (n) {
    case 6:
      return f(std::integral_constant<int, 6>{});
    case 7:
      return f(std::integral_constant<int, 7>{});
    default:
      throw std::logic_error("a chain has 6 or 7 links (build_chain)");
  }
}

}  // namespace og
