#include "core/simd.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace vgrasp {

namespace {

constexpr SimdPath kPaths[] = {SimdPath::Scalar, SimdPath::Avx2, SimdPath::Avx512};

SimdPath supported_simd() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) return SimdPath::Avx512;
  if (__builtin_cpu_supports("avx2")) return SimdPath::Avx2;
#endif
  return SimdPath::Scalar;
}

// The widest path allowed: VGRASP_SIMD read at first use, then limit_simd_path.
std::atomic<int>& simd_cap() {
  static std::atomic<int> cap = [] {
    const char* env = std::getenv("VGRASP_SIMD");
    if (env && *env) {
      if (const std::optional<SimdPath> p = simd_path_from_name(env)) return static_cast<int>(*p);
      std::fprintf(stderr, "vgrasp: VGRASP_SIMD=%s ignored: expected scalar, avx2 or avx512\n", env);
    }
    return static_cast<int>(SimdPath::Avx512);
  }();
  return cap;
}

}  // namespace

SimdPath simd_path() {
  static const SimdPath supported = supported_simd();
  return static_cast<SimdPath>(std::min(static_cast<int>(supported), simd_cap().load(std::memory_order_relaxed)));
}

SimdPath limit_simd_path(SimdPath cap) {
  return static_cast<SimdPath>(simd_cap().exchange(static_cast<int>(cap), std::memory_order_relaxed));
}

const char* simd_path_name(SimdPath p) {
  switch (p) {
    case SimdPath::Avx512:
      return "avx512";
    case SimdPath::Avx2:
      return "avx2";
    case SimdPath::Scalar:
      break;
  }
  return "scalar";
}

std::optional<SimdPath> simd_path_from_name(std::string_view name) {
  for (const SimdPath p : kPaths)
    if (name == simd_path_name(p)) return p;
  return std::nullopt;
}

}  // namespace vgrasp
