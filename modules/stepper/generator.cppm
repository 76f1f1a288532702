// SPDX-License-Identifier: MIT
// rime.stepper:generator: a lazy, move-only generator coroutine that yields references to live values.
module;
#include <coroutine>
#include <exception>
#include <iterator>
#include <memory>
#include <ranges>
#include <utility>
export module rime.stepper:generator;

export namespace rime {

// Lazy start (nothing runs before begin()), yields a reference to the live value (no copy),
// rethrows the coroutine's exception on resume, move-only; models std::ranges::input_range.
template <class T> class [[nodiscard]] Generator {
public:
  struct promise_type {
    T* current = nullptr;
    std::exception_ptr error;
    Generator get_return_object() { return Generator{Handle::from_promise(*this)}; }
    std::suspend_always initial_suspend() noexcept { return {}; }
    std::suspend_always final_suspend() noexcept { return {}; }
    std::suspend_always yield_value(T& value) noexcept { current = std::addressof(value); return {}; }
    void return_void() noexcept {}
    void unhandled_exception() noexcept { error = std::current_exception(); }
    template <class U> void await_transform(U&&) = delete;  // generators do not co_await
  };
  using Handle = std::coroutine_handle<promise_type>;

  struct sentinel {};
  class iterator {
  public:
    using iterator_concept = std::input_iterator_tag;
    using value_type = std::remove_cv_t<T>;
    using reference = T&;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    explicit iterator(Handle h) : h_(h) {}
    reference operator*() const { return *h_.promise().current; }
    T* operator->() const { return h_.promise().current; }
    iterator& operator++() { advance(h_); return *this; }
    void operator++(int) { ++*this; }
    friend bool operator==(const iterator& it, sentinel) { return !it.h_ || it.h_.done(); }
  private:
    Handle h_{};
  };

  Generator(Generator&& other) noexcept : h_(std::exchange(other.h_, {})) {}
  Generator& operator=(Generator&& other) noexcept {
    if (this != &other) { reset(); h_ = std::exchange(other.h_, {}); }
    return *this;
  }
  Generator(const Generator&) = delete;
  Generator& operator=(const Generator&) = delete;
  ~Generator() { reset(); }

  iterator begin() {
    if (h_ && !h_.done() && !h_.promise().current && !started_) { started_ = true; advance(h_); }
    return iterator{h_};
  }
  sentinel end() const noexcept { return {}; }
  bool started() const noexcept { return started_; }

private:
  explicit Generator(Handle h) : h_(h) {}
  static void advance(Handle h) {
    h.resume();
    if (h.promise().error) std::rethrow_exception(std::exchange(h.promise().error, {}));
  }
  void reset() { if (h_) { h_.destroy(); h_ = {}; } }
  Handle h_{};
  bool started_ = false;
};

}  // namespace rime
