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
    if (cpuRunsAvx512Kernels()) return Products{floatProductAvx512, halfProductAvx512, "avx512"};
    if (cpuRunsAvx2Kernels()) return Products{floatProductAvx2, halfProductAvx2, "avx2"};
    return Products{};
  }();
  return products;
}

}  // namespace hmd_planner::lean
