// SPDX-License-Identifier: MIT
#include "commands.hpp"
#include <chrono>
#include <exception>
#include <fmt/format.h>
import rime;
import rime.verify;

namespace rime::app {

int verify(const VerifyArgs& a) {
  const auto names = a.names.empty() ? verification_names() : a.names;
  int failed = 0;
  fmt::print("{:<32} {:>14} {:>14} {:>11} {:>9}  {:>7}  {}\n", "case", "measured", "expected", "error", "tolerance", "time", "");
  for (const auto& name : names) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Verification> results;
    try {
      results = run_verification(name, a.scale, a.data_dir);
    } catch (const std::exception& e) {
      fmt::print("{:<32} error: {}\n", name, e.what());
      ++failed;
      continue;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& r : results) {
      fmt::print("{:<32} {:>14.6g} {:>14.6g} {:>11.3g} {:>9.3g}  {:>6.1f}s  {}\n", r.name, r.measured, r.expected, r.error,
                 r.tolerance, seconds, !r.judged ? "reported" : r.passed() ? "pass" : "FAIL");
      fmt::print("    {}: {}\n", r.quantity, r.note);
      failed += r.passed() ? 0 : 1;
    }
  }
  fmt::print("{} failed\n", failed);
  return failed ? 1 : 0;
}

}  // namespace rime::app
