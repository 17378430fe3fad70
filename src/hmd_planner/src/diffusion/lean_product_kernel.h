#pragma once

#include <cstddef>
#include <cstdint>

// The blocked product of lean_products.h, written once over an instruction set's vector
// operations. Included only by the per-instruction-set translation units, each compiled with
// its own -m flags and passing its own Isa (a type local to that file), so every instantiation
// is distinct and nothing compiled for one instruction set is linked into another's callers.
namespace hmd_planner::lean {

// Isa provides: V; kLanes; kRowBlock (rows per block, >= 2, bounded by the vector registers: the
// block holds kRowBlock x 4 accumulators); zero(); load(const float*); load(const uint16_t*) (half
// to float); fma(a, b, c) = a * b + c; sum(V).
template <typename Isa, int Rows, int Columns, typename Weight>
inline void productTile(const Weight* w, const float* x, float* y, int depth, ptrdiff_t y_stride) {
  using V = typename Isa::V;
  V acc[Rows][Columns];
  for (int r = 0; r < Rows; ++r) {
    for (int c = 0; c < Columns; ++c) acc[r][c] = Isa::zero();
  }
  for (int k = 0; k < depth; k += Isa::kLanes) {
    V wv[Rows];
    for (int r = 0; r < Rows; ++r) wv[r] = Isa::load(w + static_cast<ptrdiff_t>(r) * depth + k);
    for (int c = 0; c < Columns; ++c) {
      const V xv = Isa::load(x + static_cast<ptrdiff_t>(c) * depth + k);
      for (int r = 0; r < Rows; ++r) acc[r][c] = Isa::fma(wv[r], xv, acc[r][c]);
    }
  }
  for (int r = 0; r < Rows; ++r) {
    for (int c = 0; c < Columns; ++c) y[r * y_stride + c] += Isa::sum(acc[r][c]);
  }
}

template <typename Isa, int Rows, typename Weight>
inline void productRows(const Weight* w, const float* x, float* y, int columns, int depth,
                        ptrdiff_t y_stride) {
  int n = 0;
  for (; n + 4 <= columns; n += 4) {
    productTile<Isa, Rows, 4>(w, x + static_cast<ptrdiff_t>(n) * depth, y + n, depth, y_stride);
  }
  for (; n < columns; ++n) {
    productTile<Isa, Rows, 1>(w, x + static_cast<ptrdiff_t>(n) * depth, y + n, depth, y_stride);
  }
}

template <typename Isa, typename Weight>
void blockedProduct(const Weight* w, const float* x, float* y, int rows, int columns, int depth,
                    ptrdiff_t y_stride) {
  int o = 0;
  for (; o + Isa::kRowBlock <= rows; o += Isa::kRowBlock) {
    productRows<Isa, Isa::kRowBlock>(w + static_cast<ptrdiff_t>(o) * depth, x, y + o * y_stride,
                                     columns, depth, y_stride);
  }
  // Channel counts are powers of two: AVX2's 3-row blocks leave 1 or 2 rows.
  for (; o + 2 <= rows; o += 2) {
    productRows<Isa, 2>(w + static_cast<ptrdiff_t>(o) * depth, x, y + o * y_stride, columns, depth,
                        y_stride);
  }
  for (; o < rows; ++o) {
    productRows<Isa, 1>(w + static_cast<ptrdiff_t>(o) * depth, x, y + o * y_stride, columns, depth,
                        y_stride);
  }
}

}  // namespace hmd_planner::lean
