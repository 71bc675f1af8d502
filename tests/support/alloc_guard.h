#pragma once
/// \file Heap-allocation guard for real-time tests. Linking teleop_test_support replaces the
/// global operator new/delete of the test binary; allocations made on the current thread while
/// an AllocGuard is alive are counted (they still succeed).
///
///   {
///     teleop::test::AllocGuard guard;
///     block.step(in, out);
///     EXPECT_EQ(guard.count(), 0);
///   }
#include <cstddef>

namespace teleop::test {

/// Counts the heap allocations made on this thread during its lifetime (guards nest).
class AllocGuard {
 public:
  /// Arms counting on this thread and remembers the current count.
  AllocGuard() noexcept;
  /// Disarms (when it is the outermost guard).
  ~AllocGuard();
  AllocGuard(const AllocGuard&) = delete;
  AllocGuard& operator=(const AllocGuard&) = delete;

  /// Allocations counted since construction.
  std::size_t count() const noexcept;

 private:
  std::size_t start_;
};

/// Total allocations counted on this thread while armed, since the program started.
std::size_t armed_allocation_count() noexcept;

}  // namespace teleop::test
