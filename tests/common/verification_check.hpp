// SPDX-License-Identifier: MIT
// How a test treats the rows of a verification case: a judged row must be within its tolerance; a row
// marked "reported, not judged" is printed (Catch2 WARN) and never asserted, since none of its outcomes
// is a failure of the model. Include before `import rime;`: the templates take rime::Verification.
#pragma once
#include <catch2/catch_test_macros.hpp>

namespace rime_test {

// One row the test judges: the case must mark it judged, and it must hold its tolerance.
template <class Row> void check_judged(const Row& v) {
  INFO(v.describe());
  CHECK(v.judged);
  CHECK(v.within_tolerance());
}

// Every row of a case: the judged ones must hold their tolerance, the reported ones are printed. At
// least one must be judged, or the test would assert nothing.
template <class Rows> void check_verification_rows(const Rows& rows) {
  int judged = 0;
  for (const auto& v : rows) {
    if (!v.judged) {
      WARN("reported: " << v.describe());
      continue;
    }
    ++judged;
    INFO(v.describe());
    CHECK(v.within_tolerance());
  }
  CHECK(judged > 0);
}

}  // namespace rime_test
