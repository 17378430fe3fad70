#pragma once

#include <cstddef>
#include <cstdint>

// The lean U-Net's convolution products, y[o * y_stride + n] += sum_k w[o][k] x[n][k] for
// o < rows, n < columns over im2col columns x [columns][depth], with the weights either float32
// or IEEE half. Register-blocked over rows and columns (each weight vector loaded once per
// column block, each column vector once per row block) and written once per instruction set in
// its own translation unit (lean_products_avx512.cpp, lean_products_avx2.cpp), so the binary
// stays portable and picks the kernels the CPU runs at load time.
namespace hmd_planner::lean {

//! Weight rows and im2col columns are padded with zeros to a multiple of this depth, so the
//! kernels never handle a tail (16 float32 lanes of AVX-512; AVX2's 8 divide it).
constexpr int kDepthAlignment = 16;

using FloatProduct = void (*)(const float* w, const float* x, float* y, int rows, int columns,
                              int depth, ptrdiff_t y_stride);
using HalfProduct = void (*)(const uint16_t* w, const float* x, float* y, int rows, int columns,
                             int depth, ptrdiff_t y_stride);

struct Products {
  FloatProduct float_weights = nullptr;  //!< null on CPUs without AVX2 and FMA
  HalfProduct half_weights = nullptr;    //!< null on CPUs without F16C as well
  const char* instruction_set = "baseline";
  //! Products of up to this many columns run on these kernels, wider ones on sgemm (0: none).
  int blocked_columns = 0;
};

//! The fastest kernels this CPU runs (checked once with cpuid).
const Products& productsForThisCpu();

//! Whether the lean U-Net splits its larger products' rows over LibTorch's intra-op threads:
//! true where the library is compiled with OpenMP, the backend of Debian's LibTorch (without it
//! at::parallel_for runs on the calling thread alone).
bool productsSplitOverThreads();

//! Whether this CPU runs the AVX2 (with F16C and FMA) and the AVX-512 kernels below.
bool cpuRunsAvx2Kernels();
bool cpuRunsAvx512Kernels();

void floatProductAvx512(const float* w, const float* x, float* y, int rows, int columns, int depth,
                        ptrdiff_t y_stride);
void halfProductAvx512(const uint16_t* w, const float* x, float* y, int rows, int columns,
                       int depth, ptrdiff_t y_stride);
void floatProductAvx2(const float* w, const float* x, float* y, int rows, int columns, int depth,
                      ptrdiff_t y_stride);
void halfProductAvx2(const uint16_t* w, const float* x, float* y, int rows, int columns, int depth,
                     ptrdiff_t y_stride);

}  // namespace hmd_planner::lean
