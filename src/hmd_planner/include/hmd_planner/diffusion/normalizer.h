#pragma once

#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace hmd_planner {

//! Per-dimension normalisation fitted on a dataset and stored with the model.
//! limits: x -> 2 (x - min) / (max - min) - 1 (Diffuser's LimitsNormalizer, Maze2D);
//! gaussian: x -> (x - mean) / std with the population std (locomotion).
class Normalizer {
 public:
  enum class Kind { kLimits, kGaussian };

  Normalizer() = default;
  //! Fits on data [N, D]; constant dimensions get a unit range so nothing divides by zero.
  static Normalizer fit(Kind kind, const torch::Tensor& data);
  static Kind parseKind(const std::string& text);

  Kind kind() const { return kind_; }
  int64_t dim() const { return static_cast<int64_t>(offset_.size()); }

  //! x [..., D] -> normalised; unnormalize clamps to [-1, 1] first for limits.
  torch::Tensor normalize(const torch::Tensor& x) const;
  torch::Tensor unnormalize(const torch::Tensor& x) const;
  //! The same maps on a column range [first, first + n) of the D dimensions.
  torch::Tensor normalizeColumns(const torch::Tensor& x, int64_t first) const;
  torch::Tensor unnormalizeColumns(const torch::Tensor& x, int64_t first) const;

  void save(YAML::Emitter& out) const;
  //! Throws std::invalid_argument naming `where` and the field at fault.
  static Normalizer load(const YAML::Node& node, const std::string& where);

 private:
  torch::Tensor offsetTensor(int64_t first, int64_t n) const;
  torch::Tensor scaleTensor(int64_t first, int64_t n) const;

  Kind kind_ = Kind::kLimits;
  // normalised = (x - offset) / scale - shift, with shift 1 for limits and 0 for gaussian.
  std::vector<double> offset_;
  std::vector<double> scale_;
};

}  // namespace hmd_planner
