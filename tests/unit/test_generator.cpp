// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <coroutine>
#include <ranges>
#include <stdexcept>
#include <vector>
import rime;

using namespace rime;

namespace {
struct Lifetime { int started = 0, destroyed = 0; };
struct Guard { Lifetime* p; ~Guard() { ++p->destroyed; } };

Generator<int> counter(Lifetime& p, int n, bool fail_at_end = false) {
  Guard g{&p};
  ++p.started;
  for (int i = 0; i < n; ++i) co_yield i;
  if (fail_at_end) throw std::runtime_error("boom");
}
}  // namespace

static_assert(std::ranges::input_range<Generator<int>>);

TEST_CASE("the generator starts lazily and yields in order", "[generator]") {
  Lifetime p;
  auto g = counter(p, 4);
  CHECK(p.started == 0);
  std::vector<int> seen;
  for (int& i : g) seen.push_back(i);
  CHECK(p.started == 1);
  CHECK(seen == std::vector<int>{0, 1, 2, 3});
}

TEST_CASE("breaking out of the loop destroys the coroutine", "[generator]") {
  Lifetime p;
  {
    auto g = counter(p, 100);
    for (int& i : g) if (i == 2) break;
    CHECK(p.destroyed == 0);
  }
  CHECK(p.destroyed == 1);
}

TEST_CASE("an exception in the coroutine reaches the caller", "[generator]") {
  Lifetime p;
  auto g = counter(p, 2, true);
  auto run = [&] { for (int& i : g) (void)i; };
  CHECK_THROWS_AS(run(), std::runtime_error);
}

TEST_CASE("the generator works with take_while", "[generator]") {
  Lifetime p;
  auto g = counter(p, 100);
  std::vector<int> seen;
  for (int i : g | std::views::take_while([](int i) { return i < 5; })) seen.push_back(i);
  CHECK(seen == std::vector<int>{0, 1, 2, 3, 4});
}

namespace {
Generator<int> live(int& seen_after) {
  int v = 1;
  co_yield v;
  seen_after = v;  // the caller wrote through the yielded reference
}
}  // namespace

TEST_CASE("a yielded value is the live object, not a copy", "[generator]") {
  int seen_after = 0;
  auto g = live(seen_after);
  for (int& v : g) v = 42;
  CHECK(seen_after == 42);
}
