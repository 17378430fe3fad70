#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "hmd_planner/training/data_parallel.h"

using hmd_planner::DataParallelConfig;
using hmd_planner::GradientAverager;

TEST(DataParallel, SingleProcessIsANoOp) {
  GradientAverager averager(DataParallelConfig{});
  auto t = torch::tensor({2.0F, 4.0F});
  averager.averageTensor(t);
  EXPECT_TRUE(torch::equal(t, torch::tensor({2.0F, 4.0F})));
  EXPECT_THROW(GradientAverager(DataParallelConfig{0, 2, "", "127.0.0.1"}), std::invalid_argument);
  EXPECT_THROW(GradientAverager(DataParallelConfig{2, 2, "/tmp/x", "127.0.0.1"}),
               std::invalid_argument);
}

// Two real processes rendezvous through a FileStore and average their gradients over Gloo on
// loopback: both must end with the mean.
TEST(DataParallel, TwoProcessesAverageGradientsOverGloo) {
  const auto store =
      std::filesystem::temp_directory_path() / ("hmd_gloo_store_" + std::to_string(::getpid()));
  std::filesystem::remove(store);
  std::vector<pid_t> children;
  for (int rank = 0; rank < 2; ++rank) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      int code = 1;
      try {
        GradientAverager averager(DataParallelConfig{rank, 2, store.string(), "127.0.0.1"});
        torch::nn::Linear layer(2, 1);
        torch::NoGradGuard no_grad;
        for (auto& p : layer->parameters()) p.mutable_grad() = torch::full_like(p, rank + 1.0);
        averager.average(*layer);
        bool ok = true;
        for (auto& p : layer->parameters()) {
          ok = ok && torch::allclose(p.grad(), torch::full_like(p, 1.5));
        }
        code = ok ? 0 : 2;
      } catch (...) {
        code = 3;
      }
      ::_exit(code);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "rank process failed";
  }
  std::filesystem::remove(store);
}
