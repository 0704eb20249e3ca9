// Counts every global operator new in the test binary that includes it, so a
// test can assert that a real-time step allocates nothing. Include it in
// exactly one source file per binary: it replaces the global operators.
#pragma once

// The replaced operator new takes its memory from malloc, so free() is the
// matching release; GCC 12 cannot see that pairing once it inlines a delete
// into a caller and warns (-Wmismatched-new-delete). For the whole test file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

#include <atomic>
#include <cstdlib>
#include <new>

namespace cadmus::test {
inline std::atomic<long> allocations{0};       // every thread's
inline thread_local long thread_allocations = 0;  // the calling thread's only
}  // namespace cadmus::test

// ThreadSanitizer's runtime, linked statically, defines these operators itself: a second
// definition does not link. Under it nothing is counted, and the counting tests' own
// check ("the counting operator new is not in use") fails them; `make tsan` leaves them out.
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CADMUS_TEST_NO_COUNTING_NEW 1
#endif
#endif

#ifndef CADMUS_TEST_NO_COUNTING_NEW
void* operator new(std::size_t size) {
  ++cadmus::test::allocations;
  ++cadmus::test::thread_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif
