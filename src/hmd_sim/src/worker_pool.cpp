#include "hmd_sim/worker_pool.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hmd_sim {

void runWorkers(int threads, const std::function<void(int)>& body) {
  std::exception_ptr failure;
  std::mutex mutex;
  std::vector<std::thread> workers;
  const int count = std::max(1, threads);
  workers.reserve(static_cast<size_t>(count));
  for (int w = 0; w < count; ++w) {
    workers.emplace_back([&, w] {
      try {
        body(w);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    });
  }
  for (auto& worker : workers) worker.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace hmd_sim
