// ThreadSanitizer annotations of a TBB fork and join (private to core).
//
// TBB guarantees that what the calling thread did before tbb::parallel_for
// happens before every body, and every body happens before parallel_for
// returns. Its synchronization is inside libtbb.so, which Debian does not
// build with ThreadSanitizer, so TSan does not see these two edges and
// reports every result a worker wrote and the caller later read (preset
// tsan, docs/testing.md). ForkJoinAnnotation states exactly these edges on
// two addresses: fork → each body and each body → join. No edge is added
// between two bodies of one loop, so races between tasks are still found.
// Bodies must use the index form of tbb::parallel_for (the index arrives by
// value): a body that reads a blocked_range or its own copy reads TBB's
// task memory, which TBB recycles between threads unseen by TSan.
// Without -fsanitize=thread every member is an empty inline function.
#pragma once

#if defined(__SANITIZE_THREAD__)
#define DSC_UNDER_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define DSC_UNDER_TSAN 1
#endif
#endif

#ifdef DSC_UNDER_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace dsc::detail {

// The two addresses the edges are stated on. They are global so that a body
// reads nothing (no captured pointer) before its acquire.
inline char g_tsan_fork = 0;
inline char g_tsan_join = 0;

class ForkJoinAnnotation {
 public:
  // On the calling thread, just before tbb::parallel_for.
  static void fork() noexcept { release(&g_tsan_fork); }
  // On the calling thread, just after tbb::parallel_for returned.
  static void join() noexcept { acquire(&g_tsan_join); }

  // In each body: constructed first, destroyed last.
  class Body {
   public:
    Body() noexcept { acquire(&g_tsan_fork); }
    ~Body() { release(&g_tsan_join); }
    Body(const Body&) = delete;
    Body& operator=(const Body&) = delete;
  };

 private:
  static void release([[maybe_unused]] char* p) noexcept {
#ifdef DSC_UNDER_TSAN
    __tsan_release(p);
#endif
  }
  static void acquire([[maybe_unused]] char* p) noexcept {
#ifdef DSC_UNDER_TSAN
    __tsan_acquire(p);
#endif
  }
};

}  // namespace dsc::detail
