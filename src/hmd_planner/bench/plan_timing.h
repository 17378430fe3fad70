#pragma once
// Timing shared by the planner benchmarks (planner_bench.cpp, locomotion_bench.cpp).
#include <chrono>

#include "hmd_planner/planning/planner.h"

namespace hmd_planner {

//! Mean wall seconds of planner.plan(request) over `repeats` seeds (0..repeats-1), after one
//! warm-up plan (first-touch allocations).
inline double secondsPerPlan(Planner& planner, PlanRequest request, int repeats) {
  planner.plan(request);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) {
    request.seed = static_cast<uint64_t>(i);
    planner.plan(request);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
}

}  // namespace hmd_planner
