// SPDX-License-Identifier: MIT
// The case a run resolves from the preset, the case file and the command line, with each parameter's source.
// Include it after every other header: it imports rime.
#pragma once
#include "commands.hpp"
#include <vector>
import rime;

namespace rime::app {

// The case as run: the preset, the case file's keys over it, the command line over both; and where each
// parameter came from: the last of the three that named or changed it.
struct ResolvedCase {
  DropletImpact impact;
  std::vector<ResolvedParameter> parameters;
};
ResolvedCase resolve(const RunArgs& a);

}  // namespace rime::app
