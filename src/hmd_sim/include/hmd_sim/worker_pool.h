#pragma once

#include <functional>

namespace hmd_sim {

//! Runs body(worker_index) on `threads` threads (at least one) and waits for all of them. The
//! first exception any worker raised is rethrown here, after every worker has stopped, so a
//! MuJoCo error in one episode reaches the caller instead of std::terminate.
void runWorkers(int threads, const std::function<void(int)>& body);

}  // namespace hmd_sim
