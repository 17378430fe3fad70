#include <c10/util/Half.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "hmd_planner/diffusion/lean_products.h"

using namespace hmd_planner;

namespace {

struct Kernels {
  const char* name;
  lean::FloatProduct float_weights;
  lean::HalfProduct half_weights;
};

// Every kernel set this CPU can run, whichever productsForThisCpu() picks.
std::vector<Kernels> runnableKernels() {
  std::vector<Kernels> kernels;
  if (lean::cpuRunsAvx2Kernels()) {
    kernels.push_back({"avx2", lean::floatProductAvx2, lean::halfProductAvx2});
  }
  if (lean::cpuRunsAvx512Kernels()) {
    kernels.push_back({"avx512", lean::floatProductAvx512, lean::halfProductAvx512});
  }
  return kernels;
}

}  // namespace

TEST(LeanProducts, EveryKernelThisCpuRunsMatchesADoublePrecisionProduct) {
  const std::vector<Kernels> kernels = runnableKernels();
  if (kernels.empty()) GTEST_SKIP() << "this CPU has neither AVX2 nor AVX-512 with F16C and FMA";
  EXPECT_STREQ(lean::productsForThisCpu().instruction_set, kernels.back().name);
  std::mt19937 rng(7);
  std::normal_distribution<float> normal;
  // Row and column counts off the 4 x 4 and 3 x 4 blocks and their 2- and 1-row tails, depths of
  // one and several vectors (1280: Diffuser's widest layer).
  for (const int rows : {1, 2, 3, 4, 5, 7, 13}) {
    for (const int columns : {1, 2, 5, 16, 37}) {
      for (const int depth : {16, 48, 160, 1280}) {
        std::vector<float> w(static_cast<size_t>(rows) * depth);
        std::vector<uint16_t> half(w.size());
        for (size_t i = 0; i < w.size(); ++i) {
          const c10::Half h(normal(rng));
          w[i] = static_cast<float>(h);  // float16 values, so both forms hold the same weights
          half[i] = h.x;
        }
        std::vector<float> x(static_cast<size_t>(columns) * depth);
        for (float& v : x) v = normal(rng);
        const ptrdiff_t stride = columns + 3;  // a row stride wider than the row
        for (const Kernels& k : kernels) {
          std::vector<float> from_float(static_cast<size_t>(rows) * stride, 1.0f);
          std::vector<float> from_half = from_float;
          k.float_weights(w.data(), x.data(), from_float.data(), rows, columns, depth, stride);
          k.half_weights(half.data(), x.data(), from_half.data(), rows, columns, depth, stride);
          for (int o = 0; o < rows; ++o) {
            for (int n = 0; n < stride; ++n) {
              double expected = 1.0;  // the kernels accumulate into y
              if (n < columns) {
                for (int d = 0; d < depth; ++d) {
                  expected += static_cast<double>(w[o * depth + d]) * x[n * depth + d];
                }
              }
              const double tolerance = 1e-5 * (1.0 + std::sqrt(static_cast<double>(depth)));
              ASSERT_NEAR(from_float[o * stride + n], expected, tolerance)
                  << k.name << " float weights, rows " << rows << " columns " << columns
                  << " depth " << depth << " at (" << o << ", " << n << ")";
              ASSERT_NEAR(from_half[o * stride + n], expected, tolerance)
                  << k.name << " half weights, rows " << rows << " columns " << columns << " depth "
                  << depth << " at (" << o << ", " << n << ")";
            }
          }
        }
      }
    }
  }
}
