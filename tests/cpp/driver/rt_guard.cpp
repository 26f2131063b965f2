#include "rt_guard.h"

#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

// Under AddressSanitizer the sanitizer owns these entry points: nothing is interposed
// and the counts are reported as unavailable (the ordinary build checks them).
#if defined(__SANITIZE_ADDRESS__)
#define VGRASP_NO_MALLOC_HOOK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VGRASP_NO_MALLOC_HOOK 1
#endif
#endif

namespace {
// Constant-initialised thread-locals in the executable: reading them never allocates.
thread_local bool t_counting = false;
thread_local std::uint64_t t_alloc = 0, t_locks = 0, t_sys = 0;
thread_local long t_sysnr[8] = {};
}  // namespace

namespace vgrasp::testing {

void count_begin() {
  t_alloc = t_locks = t_sys = 0;
  t_counting = true;
}

RtCounts count_end() {
  t_counting = false;
  RtCounts c;
  c.allocations = t_alloc;
  c.locks = t_locks;
  c.syscalls = t_sys;
  for (std::uint64_t i = 0; i < t_sys && i < 8; ++i) c.syscall_numbers[c.trapped_seen++] = t_sysnr[i];
  return c;
}

bool malloc_interposed() {
#ifdef VGRASP_NO_MALLOC_HOOK
  return false;
#else
  return true;
#endif
}

namespace {
void on_sigsys(int, siginfo_t* info, void*) {
  if (!t_counting) return;
  if (t_sys < 8) t_sysnr[t_sys] = info->si_syscall;
  ++t_sys;
}
}  // namespace

bool trap_unexpected_syscalls() {
#if defined(__x86_64__)
  // This thread's arena: a new thread's first allocation maps memory for it.
  void* volatile warm = std::malloc(4096);
  std::free(warm);
  struct sigaction sa {};
  sa.sa_sigaction = on_sigsys;
  sa.sa_flags = SA_SIGINFO;
  sigemptyset(&sa.sa_mask);
  if (sigaction(SIGSYS, &sa, nullptr) != 0) return false;
  // Allowed: the driver's datagram I/O, the sleep and clock reads, and what a thread
  // needs to return from a signal and to end.
  const unsigned allowed[] = {SYS_recvmsg,       SYS_recvfrom,     SYS_sendto, SYS_sendmsg,    SYS_clock_nanosleep,
                              SYS_clock_gettime, SYS_rt_sigreturn, SYS_exit,   SYS_exit_group, SYS_madvise};
  constexpr std::size_t n = sizeof allowed / sizeof allowed[0];
  sock_filter prog[4 + 2 * n + 2];
  std::size_t k = 0;
  prog[k++] = BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, arch));
  prog[k++] = BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, AUDIT_ARCH_X86_64, 1, 0);
  prog[k++] = BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW);
  prog[k++] = BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr));
  for (unsigned nr : allowed) {
    prog[k++] = BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, nr, 0, 1);
    prog[k++] = BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW);
  }
  prog[k++] = BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_TRAP);
  sock_fprog fprog{static_cast<unsigned short>(k), prog};
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return false;
  return prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &fprog) == 0;
#else
  return false;
#endif
}

}  // namespace vgrasp::testing

// ---- interposed allocation and lock entry points (count, then forward)
#ifndef VGRASP_NO_MALLOC_HOOK

// glibc's own entry points under their compatibility names (bound by version, since the
// plain names are the ones interposed here).
__asm__(".symver vgrasp_real_mutex_lock, __pthread_mutex_lock@GLIBC_2.2.5");
__asm__(".symver vgrasp_real_mutex_trylock, __pthread_mutex_trylock@GLIBC_2.2.5");

extern "C" {
int vgrasp_real_mutex_lock(pthread_mutex_t*);
int vgrasp_real_mutex_trylock(pthread_mutex_t*);

int pthread_mutex_lock(pthread_mutex_t* m) {
  if (t_counting) ++t_locks;
  return vgrasp_real_mutex_lock(m);
}
int pthread_mutex_trylock(pthread_mutex_t* m) {
  if (t_counting) ++t_locks;
  return vgrasp_real_mutex_trylock(m);
}

void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  if (t_counting) ++t_alloc;
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  if (t_counting) ++t_alloc;
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  if (t_counting) ++t_alloc;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  if (t_counting) ++t_alloc;
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  if (t_counting) ++t_alloc;
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  if (t_counting) ++t_alloc;
  void* p = __libc_memalign(a, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

// operator new goes through the interposed malloc, which counts it.
void* operator new(std::size_t n) {
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif  // VGRASP_NO_MALLOC_HOOK
