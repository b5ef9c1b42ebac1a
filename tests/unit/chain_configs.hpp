#pragma once
// The four chains every chain test runs on: both presets, both root sides, each pivot.
#include "core/chain.hpp"

namespace og::test {

struct ChainConfig {
  Preset preset;
  Side root;
  Pivot pivot;
};
inline constexpr ChainConfig kChainConfigs[] = {{Preset::kFoot7, Side::kRight, Pivot::kHeel},
                                                {Preset::kFoot7, Side::kLeft, Pivot::kToe},
                                                {Preset::kPaper6, Side::kRight, Pivot::kAnkle},
                                                {Preset::kPaper6, Side::kLeft, Pivot::kAnkle}};

}  // namespace og::test
