// Compiled with -mavx2 -mf16c -mfma (CMakeLists.txt); called only where cpuid reports them.
#include <immintrin.h>

#include "hmd_planner/diffusion/lean_products.h"
#include "lean_product_kernel.h"

namespace hmd_planner::lean {
namespace {

struct Avx2 {
  using V = __m256;
  static constexpr int kLanes = 8;
  // 12 accumulators + 3 weights + 1 column: all 16 registers, 7 loads per 12 FMAs (2 rows: 6 per 8)
  static constexpr int kRowBlock = 3;
  static V zero() { return _mm256_setzero_ps(); }
  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static V load(const uint16_t* p) {
    return _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  static V fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static float sum(V a) {
    __m128 s = _mm_add_ps(_mm256_castps256_ps128(a), _mm256_extractf128_ps(a, 1));
    s = _mm_add_ps(s, _mm_movehl_ps(s, s));
    s = _mm_add_ss(s, _mm_movehdup_ps(s));
    return _mm_cvtss_f32(s);
  }
};

}  // namespace

void floatProductAvx2(const float* w, const float* x, float* y, int rows, int columns, int depth,
                      ptrdiff_t y_stride) {
  blockedProduct<Avx2>(w, x, y, rows, columns, depth, y_stride);
}

void halfProductAvx2(const uint16_t* w, const float* x, float* y, int rows, int columns, int depth,
                     ptrdiff_t y_stride) {
  blockedProduct<Avx2>(w, x, y, rows, columns, depth, y_stride);
}

}  // namespace hmd_planner::lean
