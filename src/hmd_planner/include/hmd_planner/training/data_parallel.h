#pragma once

#include <torch/torch.h>

#include <memory>
#include <string>

namespace hmd_planner {

//! Where this process stands in a data-parallel run.
struct DataParallelConfig {
  int rank = 0;
  int world_size = 1;
  //! Rendezvous through a file every process can reach (a shared directory), as c10d's
  //! FileStore does; across hosts, a network file system.
  std::string store_path;
  //! Interface address Gloo binds to ("127.0.0.1" on one machine).
  std::string hostname = "127.0.0.1";

  bool enabled() const { return world_size > 1; }
  //! HMD_RANK, HMD_WORLD_SIZE, HMD_STORE and HMD_HOSTNAME; a single process when unset.
  static DataParallelConfig fromEnvironment();
};

//! The seam for data-parallel training with LibTorch's c10d Gloo process group: every process
//! draws its own batches and, after backward, averages the gradients of all processes, so each
//! optimiser step sees world_size x batch samples. A no-op for a single process.
class GradientAverager {
 public:
  explicit GradientAverager(const DataParallelConfig& config);
  ~GradientAverager();
  GradientAverager(const GradientAverager&) = delete;
  GradientAverager& operator=(const GradientAverager&) = delete;

  //! All-reduces (mean) the gradients of `module` in one flattened buffer.
  void average(torch::nn::Module& module);
  //! All-reduces (mean) an arbitrary tensor in place, e.g. a logged loss.
  void averageTensor(torch::Tensor& tensor);
  const DataParallelConfig& config() const { return config_; }

 private:
  struct Group;
  DataParallelConfig config_;
  std::unique_ptr<Group> group_;
};

}  // namespace hmd_planner
