// NRLMSISE-00's batch exponential (nrlmsise00_detail.hpp's exp_in_place): glibc's vector math library (libmvec,
// the functions GCC calls for `#pragma omp simd` loops: _ZGVdN4v_exp with AVX2, 4 lanes; _ZGVbN2v_exp with SSE2,
// 2 lanes). Both give the same values (measured on 4 096 arguments in [−30, 5]: equal to the last bit), within
// 2 ulp of the scalar std::exp (glibc: < 1 ulp), and take ≈ 1.3 / 3.8 ns a value against std::exp's 8.8 ns.
// Without libmvec (nrlmsise00.cmake defines DTES_HAVE_LIBMVEC where it links it): the scalar std::exp.
#include <cmath>

#include "nrlmsise00_detail.hpp"

#if defined(DTES_HAVE_LIBMVEC) && defined(__x86_64__)
#include <immintrin.h>

extern "C" __m128d _ZGVbN2v_exp(__m128d);
// The AVX2 entry point is declared with the AVX2 target too: clang refuses a __m256d argument to a function
// compiled without AVX (it would change the calling convention), even when the caller enables it.
extern "C" __attribute__((target("avx2"))) __m256d _ZGVdN4v_exp(__m256d);

namespace dtes::lifetime::nrlmsise00::detail {
namespace {

__attribute__((target("avx2"))) void exp_avx2(double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 4) _mm256_storeu_pd(x + i, _ZGVdN4v_exp(_mm256_loadu_pd(x + i)));
}

void exp_sse2(double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 2) _mm_storeu_pd(x + i, _ZGVbN2v_exp(_mm_loadu_pd(x + i)));
}

}  // namespace

void exp_in_place(double* x, std::size_t n) {
  if (cpu_has_avx2())
    exp_avx2(x, n);
  else
    exp_sse2(x, n);
}

}  // namespace dtes::lifetime::nrlmsise00::detail

#else

namespace dtes::lifetime::nrlmsise00::detail {
void exp_in_place(double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) x[i] = std::exp(x[i]);
}
}  // namespace dtes::lifetime::nrlmsise00::detail

#endif
