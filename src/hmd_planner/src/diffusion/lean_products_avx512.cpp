// Compiled with -mavx512f -mf16c -mfma (CMakeLists.txt); called only where cpuid reports them.
#include <immintrin.h>

// GCC 12's AVX-512 intrinsics start many results from _mm512_undefined_ps() and then warn, where
// they are inlined, that it is uninitialised (GCC bug 105593); the values are all written.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "hmd_planner/diffusion/lean_products.h"
#include "lean_product_kernel.h"

namespace hmd_planner::lean {
namespace {

struct Avx512 {
  using V = __m512;
  static constexpr int kLanes = 16;
  static constexpr int kRowBlock = 4;  // 16 accumulators + 4 weights + 1 column of 32 registers
  static V zero() { return _mm512_setzero_ps(); }
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static V load(const uint16_t* p) {
    return _mm512_cvtph_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
  }
  static V fma(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
  static float sum(V a) { return _mm512_reduce_add_ps(a); }
};

}  // namespace

void floatProductAvx512(const float* w, const float* x, float* y, int rows, int columns, int depth,
                        ptrdiff_t y_stride) {
  blockedProduct<Avx512>(w, x, y, rows, columns, depth, y_stride);
}

void halfProductAvx512(const uint16_t* w, const float* x, float* y, int rows, int columns,
                       int depth, ptrdiff_t y_stride) {
  blockedProduct<Avx512>(w, x, y, rows, columns, depth, y_stride);
}

}  // namespace hmd_planner::lean
