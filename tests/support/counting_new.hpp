// Test helper: counts the allocations of a call. The binary must link
// tests/support/counting_new.cpp, which replaces the global operator new / delete.
#pragma once

#include <atomic>

namespace twolink::test {

extern std::atomic<bool> g_counting;
extern std::atomic<long> g_allocations;

/// Counts the allocations of `call()`.
template <class Call>
long allocations_of(Call&& call) {
  g_allocations.store(0);
  g_counting.store(true);
  call();
  g_counting.store(false);
  return g_allocations.load();
}

}  // namespace twolink::test
