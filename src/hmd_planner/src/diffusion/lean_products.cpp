#include "hmd_planner/diffusion/lean_products.h"

#include <cpuid.h>

namespace hmd_planner::lean {
namespace {

// F16C and FMA from cpuid leaf 1 (ecx bits 29 and 12): clang's __builtin_cpu_supports has no
// name for F16C.
bool cpuHasF16cAndFma() {
  unsigned eax = 0;
  unsigned ebx = 0;
  unsigned ecx = 0;
  unsigned edx = 0;
  if (__get_cpuid(1, &eax, &ebx, &ecx, &edx) == 0) return false;
  return (ecx & (1u << 29)) != 0 && (ecx & (1u << 12)) != 0;
}

}  // namespace

bool productsSplitOverThreads() {
#ifdef _OPENMP
  return true;
#else
  return false;
#endif
}

bool cpuRunsAvx2Kernels() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && cpuHasF16cAndFma();
}

bool cpuRunsAvx512Kernels() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && cpuHasF16cAndFma();
}

const Products& productsForThisCpu() {
  static const Products products = [] {
    // The column limits are where the single-threaded kernels stop beating LibTorch's sgemm on
    // both cores (hmd_diffusion_bench, docs/throughput.md): on AVX-512 measured faster at 16 to
    // 728 columns and for Diffuser's 256-channel network at 384; on AVX2 (half the lanes) 1.3-1.7x
    // at 224 columns, 0.9-1.2x at 728 and 0.7-0.9x for Diffuser at 384.
    if (cpuRunsAvx512Kernels()) {
      return Products{floatProductAvx512, halfProductAvx512, "avx512", 1024};
    }
    if (cpuRunsAvx2Kernels()) return Products{floatProductAvx2, halfProductAvx2, "avx2", 256};
    return Products{};
  }();
  return products;
}

}  // namespace hmd_planner::lean
