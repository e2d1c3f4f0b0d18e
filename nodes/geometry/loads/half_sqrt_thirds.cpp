// The kernels of half_sqrt_thirds (see half_sqrt_thirds.hpp). The build targets baseline
// x86-64 (SSE2, 2 lanes); AVX-512 (8 lanes) took 0.08 ms for 2e5 values here against 0.32 ms
// with SSE2 (0.16 ms AVX). The vectors' upper halves are cleared (vzeroupper) before any SSE
// code runs again: GCC does not insert it in a target("avx") function of an SSE2 build, and
// without it every later SSE instruction of the process paid a transition penalty (a
// HeightSolve move 7.8 -> 14 ms at 10^4).
#include "geometry/loads/half_sqrt_thirds.hpp"

#include <Eigen/Core>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GNUC__)
#define VAULTGRAPH_X86_KERNELS 1
#include <immintrin.h>
#endif

namespace vaultgraph::geometry {

namespace {

void half_sqrt_thirds_portable(double* t, std::size_t n) {
  Eigen::Map<Eigen::ArrayXd> a(t, Eigen::Index(n));
  a = (0.5 * a.sqrt()) / 3.0;
}

#ifdef VAULTGRAPH_X86_KERNELS
__attribute__((target("avx512f"))) void half_sqrt_thirds_avx512(double* t, std::size_t n) {
  const __m512d half = _mm512_set1_pd(0.5), three = _mm512_set1_pd(3.0);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
    _mm512_storeu_pd(
        t + i, _mm512_div_pd(_mm512_mul_pd(half, _mm512_sqrt_pd(_mm512_loadu_pd(t + i))), three));
  _mm256_zeroupper();
  half_sqrt_thirds_portable(t + i, n - i);
}

__attribute__((target("avx"))) void half_sqrt_thirds_avx(double* t, std::size_t n) {
  const __m256d half = _mm256_set1_pd(0.5), three = _mm256_set1_pd(3.0);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    _mm256_storeu_pd(
        t + i, _mm256_div_pd(_mm256_mul_pd(half, _mm256_sqrt_pd(_mm256_loadu_pd(t + i))), three));
  _mm256_zeroupper();
  half_sqrt_thirds_portable(t + i, n - i);
}
#endif

SimdWidth widest_supported() {
  static const SimdWidth w = simd_width_supported(SimdWidth::avx512) ? SimdWidth::avx512
                             : simd_width_supported(SimdWidth::avx)  ? SimdWidth::avx
                                                                     : SimdWidth::sse2;
  return w;
}

}  // namespace

bool simd_width_supported(SimdWidth width) {
  switch (width) {
    case SimdWidth::widest:
    case SimdWidth::sse2:
      return true;
#ifdef VAULTGRAPH_X86_KERNELS
    // (also checks that the operating system saves the wider registers)
    case SimdWidth::avx:
      return __builtin_cpu_supports("avx");
    case SimdWidth::avx512:
      return __builtin_cpu_supports("avx512f");
#else
    default:
      return false;
#endif
  }
  return false;
}

void half_sqrt_thirds(double* t, std::size_t n, SimdWidth width) {
  if (width == SimdWidth::widest) width = widest_supported();
  if (!simd_width_supported(width))
    throw std::invalid_argument("half_sqrt_thirds: this CPU has no such vector width");
#ifdef VAULTGRAPH_X86_KERNELS
  if (width == SimdWidth::avx512) return half_sqrt_thirds_avx512(t, n);
  if (width == SimdWidth::avx) return half_sqrt_thirds_avx(t, n);
#endif
  half_sqrt_thirds_portable(t, n);
}

}  // namespace vaultgraph::geometry
