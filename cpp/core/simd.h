// Which instruction set the batched numerical kernels use (the grasp quality's lanes,
// grasp/quality.cpp; the force-closure plane test, grasp/epsilon.cpp). Every path gives the
// same values to the bit; the choice only changes speed.
#pragma once

#include <optional>
#include <string_view>

namespace vgrasp {

/// The instruction sets the kernels can use, narrowest first.
enum class SimdPath { Scalar = 0, Avx2 = 1, Avx512 = 2 };
/// The path the kernels take: the widest this processor has, capped by the environment
/// variable VGRASP_SIMD (scalar, avx2 or avx512; read once; any other value is ignored with
/// a one-line warning on stderr) and by limit_simd_path.
SimdPath simd_path();
/// Caps the path for the whole process (tests and benchmarks compare them); returns the
/// cap before.
SimdPath limit_simd_path(SimdPath cap);
/// "scalar", "avx2", "avx512".
const char* simd_path_name(SimdPath p);
/// The path of one of those names; nullopt for any other.
std::optional<SimdPath> simd_path_from_name(std::string_view name);

}  // namespace vgrasp
