#include "hmd_planner/training/data_parallel.h"

#include <cstdlib>
#include <stdexcept>
#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>

namespace hmd_planner {

struct GradientAverager::Group {
  c10::intrusive_ptr<c10d::ProcessGroupGloo> process_group;
};

namespace {

int envInt(const char* name, int fallback) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return fallback;
  char* end = nullptr;
  const long parsed = std::strtol(value, &end, 10);
  if (*end != '\0' || parsed < 0) {
    throw std::invalid_argument(std::string(name) + ": '" + value +
                                "' is not a non-negative integer");
  }
  return static_cast<int>(parsed);
}

std::string envText(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value == nullptr || *value == '\0' ? fallback : value;
}

}  // namespace

DataParallelConfig DataParallelConfig::fromEnvironment() {
  DataParallelConfig config;
  config.rank = envInt("HMD_RANK", 0);
  config.world_size = envInt("HMD_WORLD_SIZE", 1);
  config.store_path = envText("HMD_STORE", "");
  config.hostname = envText("HMD_HOSTNAME", config.hostname);
  return config;
}

GradientAverager::GradientAverager(const DataParallelConfig& config) : config_(config) {
  if (config.world_size < 1 || config.rank < 0 || config.rank >= config.world_size) {
    throw std::invalid_argument("data parallel: rank must be in [0, world_size)");
  }
  if (!config.enabled()) return;
  if (config.store_path.empty()) {
    throw std::invalid_argument(
        "data parallel: HMD_STORE (a rendezvous file path) is required "
        "when HMD_WORLD_SIZE > 1");
  }
  auto store = c10::make_intrusive<c10d::FileStore>(config.store_path, config.world_size);
  auto options = c10d::ProcessGroupGloo::Options::create();
  options->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname(config.hostname));
  group_ = std::make_unique<Group>();
  group_->process_group =
      c10::make_intrusive<c10d::ProcessGroupGloo>(store, config.rank, config.world_size, options);
}

GradientAverager::~GradientAverager() = default;

void GradientAverager::averageTensor(torch::Tensor& tensor) {
  if (!config_.enabled()) return;
  std::vector<at::Tensor> tensors{tensor};
  group_->process_group->allreduce(tensors)->wait();
  tensor.div_(config_.world_size);
}

void GradientAverager::average(torch::nn::Module& module) {
  if (!config_.enabled()) return;
  std::vector<torch::Tensor> grads;
  for (const auto& p : module.parameters()) {
    if (p.grad().defined()) grads.push_back(p.grad().view(-1));
  }
  // One collective over a flat copy instead of one per parameter tensor.
  torch::Tensor flat = torch::cat(grads);
  averageTensor(flat);
  int64_t offset = 0;
  for (const auto& p : module.parameters()) {
    if (!p.grad().defined()) continue;
    const int64_t n = p.grad().numel();
    p.grad().view(-1).copy_(flat.narrow(0, offset, n));
    offset += n;
  }
}

}  // namespace hmd_planner
