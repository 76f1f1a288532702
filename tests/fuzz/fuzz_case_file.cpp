// SPDX-License-Identifier: MIT
// libFuzzer target: the case-file parser must answer any input with a case or an InputError.
// Built in the asan preset, where the whole library is instrumented (ASan, UBSan, coverage).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
import rime;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rime::DropletImpact d = rime::hu_case(2.0, 10);
  try {
    rime::apply_case_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml", d);
    // what the parser accepted must also pass the case's own checks or be refused by them
    if (d.cells <= 12) (void)rime::droplet_on_wall<2>(d);
  } catch (const rime::InputError&) {
  }
  return 0;
}
