// Test instruments for the real-time path, on the calling thread only:
//  - heap allocations (operator new and the malloc family, interposed in the test binary),
//  - mutex locks (pthread_mutex_lock / trylock, interposed),
//  - system calls outside an allowed list (a seccomp filter that traps them; Linux x86-64).
// Counting is switched on per thread, so other threads (a peer, gtest) are not counted.
#pragma once

#include <cstdint>

namespace vgrasp::testing {

struct RtCounts {
  std::uint64_t allocations = 0;
  std::uint64_t locks = 0;
  std::uint64_t syscalls = 0;
  int trapped_seen = 0;          ///< how many of syscall_numbers are set
  long syscall_numbers[8] = {};  ///< the first few trapped (syscall numbers)
};

/// Counting on/off for the calling thread; read() returns and clears this thread's counts.
void count_begin();
RtCounts count_end();

/// Installs, on the calling thread (irreversibly: use a thread of its own), a seccomp
/// filter under which every system call but the I/O and sleep the loop may make traps
/// and is counted while counting is on (the trapped call does not run). It first makes
/// this thread's malloc arena exist (a new thread's first allocation maps memory), so
/// allocations after it need no system call. Returns false where seccomp is unavailable.
bool trap_unexpected_syscalls();

/// Whether allocations and locks are interposed in this build (not under AddressSanitizer).
bool malloc_interposed();

}  // namespace vgrasp::testing
