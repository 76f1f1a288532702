// SPDX-License-Identifier: MIT
// Steps a small impact through the installed library and checks that the droplet spreads.
#include <cstdio>
import rime;

int main() {
  rime::DropletImpact d = rime::hu_case(2.0, 5);
  d.heat = false;
  double spreading = 0.0;
  for (const auto& s : rime::simulate(rime::droplet_on_wall<2>(d), {.t_end = 1e-3}))
    spreading = s.obs.spreading;
  std::printf("consumer: spreading after 1 ms = %.3f\n", spreading);
  return spreading > 1.0 ? 0 : 1;
}
