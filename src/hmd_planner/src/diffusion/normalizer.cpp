#include "hmd_planner/diffusion/normalizer.h"

#include <cmath>
#include <stdexcept>

namespace hmd_planner {

Normalizer::Kind Normalizer::parseKind(const std::string& text) {
  if (text == "limits") return Kind::kLimits;
  if (text == "gaussian") return Kind::kGaussian;
  throw std::invalid_argument("normalizer: '" + text +
                              "' is not a kind, expected limits or gaussian");
}

Normalizer Normalizer::fit(Kind kind, const torch::Tensor& data) {
  if (data.dim() != 2 || data.size(0) == 0) {
    throw std::invalid_argument("normalizer: fit needs a non-empty [N, D] tensor");
  }
  const torch::Tensor d = data.to(torch::kFloat64);
  Normalizer n;
  n.kind_ = kind;
  torch::Tensor offset;
  torch::Tensor scale;
  if (kind == Kind::kLimits) {
    offset = std::get<0>(d.min(0));
    scale = (std::get<0>(d.max(0)) - offset) / 2.0;
  } else {
    offset = d.mean(0);
    scale = d.std(0, /*unbiased=*/false);
  }
  for (int64_t i = 0; i < d.size(1); ++i) {
    const double s = scale[i].item<double>();
    n.offset_.push_back(offset[i].item<double>());
    n.scale_.push_back(s > 1e-12 ? s : 1.0);
  }
  return n;
}

torch::Tensor Normalizer::offsetTensor(int64_t first, int64_t n) const {
  return torch::tensor(std::vector<double>(offset_.begin() + first, offset_.begin() + first + n))
      .to(torch::kFloat32);
}

torch::Tensor Normalizer::scaleTensor(int64_t first, int64_t n) const {
  return torch::tensor(std::vector<double>(scale_.begin() + first, scale_.begin() + first + n))
      .to(torch::kFloat32);
}

torch::Tensor Normalizer::normalizeColumns(const torch::Tensor& x, int64_t first) const {
  const int64_t n = x.size(-1);
  if (first < 0 || first + n > dim()) throw std::invalid_argument("normalizer: column range");
  const torch::Tensor out = (x - offsetTensor(first, n)) / scaleTensor(first, n);
  return kind_ == Kind::kLimits ? out - 1.0 : out;
}

torch::Tensor Normalizer::unnormalizeColumns(const torch::Tensor& x, int64_t first) const {
  const int64_t n = x.size(-1);
  if (first < 0 || first + n > dim()) throw std::invalid_argument("normalizer: column range");
  const torch::Tensor base = kind_ == Kind::kLimits ? x.clamp(-1.0, 1.0) + 1.0 : x;
  return base * scaleTensor(first, n) + offsetTensor(first, n);
}

torch::Tensor Normalizer::normalize(const torch::Tensor& x) const { return normalizeColumns(x, 0); }
torch::Tensor Normalizer::unnormalize(const torch::Tensor& x) const {
  return unnormalizeColumns(x, 0);
}

void Normalizer::save(YAML::Emitter& out) const {
  out << YAML::BeginMap;
  out << YAML::Key << "kind" << YAML::Value << (kind_ == Kind::kLimits ? "limits" : "gaussian");
  out << YAML::Key << "offset" << YAML::Value << YAML::Flow << offset_;
  out << YAML::Key << "scale" << YAML::Value << YAML::Flow << scale_;
  out << YAML::EndMap;
}

Normalizer Normalizer::load(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsMap()) throw std::invalid_argument(where + ": missing map 'normalizer'");
  Normalizer n;
  try {
    n.kind_ = parseKind(node["kind"].as<std::string>());
    n.offset_ = node["offset"].as<std::vector<double>>();
    n.scale_ = node["scale"].as<std::vector<double>>();
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": field 'normalizer' is malformed (" + e.what() + ")");
  }
  if (n.offset_.size() != n.scale_.size() || n.offset_.empty()) {
    throw std::invalid_argument(where +
                                ": normalizer 'offset' and 'scale' must have the same, "
                                "non-zero length");
  }
  for (size_t i = 0; i < n.scale_.size(); ++i) {
    if (!std::isfinite(n.offset_[i]) || !std::isfinite(n.scale_[i]) || n.scale_[i] <= 0) {
      throw std::invalid_argument(where + ": normalizer entry " + std::to_string(i) +
                                  " must be finite with a positive scale");
    }
  }
  return n;
}

}  // namespace hmd_planner
