#include "hmd_planner/training/trajectory_dataset.h"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "hmd_sim/dataset_bag.h"

namespace hmd_planner {
namespace {

// The [actions, observations] columns of every record, for fitting a normaliser.
torch::Tensor stackColumns(const std::vector<hmd_sim::TrajectoryRecord>& records) {
  int64_t rows = 0;
  for (const auto& r : records) rows += r.length();
  const int da = records.front().action_dim;
  const int dobs = records.front().obs_dim;
  torch::Tensor out = torch::empty({rows, da + dobs});
  float* dst = out.data_ptr<float>();
  for (const auto& r : records) {
    for (int t = 0; t < r.length(); ++t) {
      std::memcpy(dst, r.actions.data() + static_cast<size_t>(t * da), sizeof(float) * da);
      std::memcpy(dst + da, r.observationAt(t), sizeof(float) * dobs);
      dst += da + dobs;
    }
  }
  return out;
}

void requireConsistent(const std::vector<hmd_sim::TrajectoryRecord>& records) {
  if (records.empty()) throw std::invalid_argument("dataset: no trajectories");
  const auto& first = records.front();
  for (size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    hmd_sim::validateRecord(r, "dataset: trajectory " + std::to_string(i));
    if (r.obs_dim != first.obs_dim || r.action_dim != first.action_dim || r.scene != first.scene) {
      throw std::invalid_argument("dataset: trajectory " + std::to_string(i) + " is " + r.scene +
                                  " (obs " + std::to_string(r.obs_dim) + ", action " +
                                  std::to_string(r.action_dim) + "), expected " + first.scene +
                                  " (obs " + std::to_string(first.obs_dim) + ", action " +
                                  std::to_string(first.action_dim) + ")");
    }
  }
}

}  // namespace

TrajectoryDataset::TrajectoryDataset(const std::vector<hmd_sim::TrajectoryRecord>& records,
                                     Normalizer::Kind normalizer_kind) {
  requireConsistent(records);
  normalizer_ = Normalizer::fit(normalizer_kind, stackColumns(records));
  load(records);
}

TrajectoryDataset::TrajectoryDataset(const std::vector<hmd_sim::TrajectoryRecord>& records,
                                     Normalizer normalizer)
    : normalizer_(std::move(normalizer)) {
  requireConsistent(records);
  if (normalizer_.dim() != records.front().action_dim + records.front().obs_dim) {
    throw std::invalid_argument(
        "dataset: the normalizer covers " + std::to_string(normalizer_.dim()) +
        " columns, the data have action_dim + obs_dim = " +
        std::to_string(records.front().action_dim + records.front().obs_dim));
  }
  load(records);
}

std::vector<hmd_sim::TrajectoryRecord> TrajectoryDataset::readBags(
    const std::vector<std::string>& bags) {
  std::vector<hmd_sim::TrajectoryRecord> all;
  for (const auto& bag : bags) {
    auto records = hmd_sim::readDatasetBag(bag);
    all.insert(all.end(), std::make_move_iterator(records.begin()),
               std::make_move_iterator(records.end()));
  }
  return all;
}

void TrajectoryDataset::load(const std::vector<hmd_sim::TrajectoryRecord>& records) {
  scene_ = records.front().scene;
  obs_dim_ = records.front().obs_dim;
  action_dim_ = records.front().action_dim;
  const torch::Tensor normalized = normalizer_.normalize(stackColumns(records)).contiguous();
  const float* src = normalized.data_ptr<float>();
  const int width = rowWidth();
  const int columns = width - 1;
  rows_.resize(static_cast<size_t>(normalized.size(0) * width));
  int64_t row = 0;
  for (const auto& r : records) {
    offsets_.push_back(row);
    lengths_.push_back(r.length());
    terminated_.push_back(static_cast<char>(r.terminated));
    for (int t = 0; t < r.length(); ++t, ++row) {
      float* dst = rows_.data() + row * width;
      std::memcpy(dst, src + row * columns, sizeof(float) * columns);
      dst[columns] = r.rewards[static_cast<size_t>(t)];
    }
  }
}

int TrajectoryDataset::maxLength() const {
  return lengths_.empty() ? 0 : *std::max_element(lengths_.begin(), lengths_.end());
}

std::string WindowSpec::validationError() const {
  if (horizon < 1) return "field 'horizon' must be >= 1";
  if (stride < 1) return "field 'stride' must be >= 1";
  if (pad_end < 0 || pad_end >= horizon) {
    return "field 'pad_end' must be 0 to horizon - 1 (" + std::to_string(horizon - 1) + "), got " +
           std::to_string(pad_end);
  }
  if (pad_end > 0 && include_actions) {
    // A padded row would repeat an action the agent did not take there.
    return "field 'pad_end' must be 0 when include_actions is true";
  }
  return "";
}

WindowSampler::WindowSampler(const TrajectoryDataset& dataset, WindowSpec spec, uint64_t seed)
    : dataset_(dataset), spec_(spec), rng_(seed) {
  if (const std::string error = spec.validationError(); !error.empty()) {
    throw std::invalid_argument("window: " + error);
  }
  int64_t total = 0;
  for (int64_t i = 0; i < dataset.trajectories(); ++i) {
    const int64_t windows = std::max<int64_t>(0, dataset.length(i) - spec.coveredSpan() + 1);
    total += windows;
    holding_ += windows > 0 ? 1 : 0;
    cumulative_.push_back(total);
  }
  if (total == 0) {
    throw std::invalid_argument(
        "window: no trajectory spans " + std::to_string(spec.coveredSpan()) + " steps (horizon " +
        std::to_string(spec.horizon) + " x stride " + std::to_string(spec.stride) +
        "); the longest has " + std::to_string(dataset.maxLength()));
  }
}

void WindowSampler::pick(int64_t* trajectory, int* start) {
  std::uniform_int_distribution<int64_t> uniform(0, cumulative_.back() - 1);
  const int64_t k = uniform(rng_);
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), k);
  *trajectory = it - cumulative_.begin();
  const int64_t before = *trajectory == 0 ? 0 : cumulative_[static_cast<size_t>(*trajectory - 1)];
  *start = static_cast<int>(k - before);
}

torch::Tensor WindowSampler::gather(int64_t batch, int first_column, int width,
                                    std::vector<std::pair<int64_t, int>>* origins) {
  torch::Tensor out = torch::empty({batch, spec_.horizon, width});
  float* dst = out.data_ptr<float>();
  if (origins != nullptr) origins->clear();
  for (int64_t b = 0; b < batch; ++b) {
    int64_t trajectory = 0;
    int start = 0;
    pick(&trajectory, &start);
    if (origins != nullptr) origins->emplace_back(trajectory, start);
    const int last = dataset_.length(trajectory) - 1;
    for (int h = 0; h < spec_.horizon; ++h, dst += width) {
      std::memcpy(dst,
                  dataset_.row(trajectory, std::min(start + h * spec_.stride, last)) + first_column,
                  sizeof(float) * width);
    }
  }
  return out;
}

torch::Tensor WindowSampler::sample(int64_t batch) {
  const int da = dataset_.actionDim();
  return gather(batch, spec_.include_actions ? 0 : da, spec_.channels(da, dataset_.obsDim()));
}

torch::Tensor WindowSampler::sample(int64_t batch, std::vector<std::pair<int64_t, int>>* origins) {
  const int da = dataset_.actionDim();
  return gather(batch, spec_.include_actions ? 0 : da, spec_.channels(da, dataset_.obsDim()),
                origins);
}

torch::Tensor WindowSampler::sampleRows(int64_t batch) {
  return gather(batch, 0, dataset_.rowWidth());
}

std::string WindowSampler::rngState() const {
  std::ostringstream out;
  out << rng_;
  return out.str();
}

void WindowSampler::setRngState(const std::string& state) {
  std::istringstream in(state);
  in >> rng_;
  if (!in) throw std::invalid_argument("window: malformed sampler state");
}

}  // namespace hmd_planner
