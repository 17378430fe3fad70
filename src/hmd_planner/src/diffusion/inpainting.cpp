#include "hmd_planner/diffusion/inpainting.h"

#include <stdexcept>
#include <string>

namespace hmd_planner {

Inpainting::Inpainting(int64_t batch, int64_t horizon, int64_t channels)
    : mask_(torch::zeros({batch, horizon, channels}, torch::kBool)),
      values_(torch::zeros({batch, horizon, channels})) {}

void Inpainting::requireShape(const char* what, int64_t t0, int64_t steps, int64_t first,
                              int64_t width) const {
  if (!mask_.defined()) throw std::logic_error("inpainting: not sized");
  if (t0 < 0 || t0 + steps > mask_.size(1) || first < 0 || first + width > mask_.size(2)) {
    throw std::invalid_argument(std::string("inpainting: ") + what + " at time " +
                                std::to_string(t0) + " (+" + std::to_string(steps) + "), columns " +
                                std::to_string(first) + "+" + std::to_string(width) +
                                " falls outside [" + std::to_string(mask_.size(1)) + " x " +
                                std::to_string(mask_.size(2)) + "]");
  }
}

Inpainting& Inpainting::set(int64_t t, int64_t first_column, const torch::Tensor& values) {
  const torch::Tensor v =
      values.dim() == 1 ? values.unsqueeze(0).expand({mask_.size(0), -1}) : values;
  requireShape("condition", t, 1, first_column, v.size(-1));
  if (v.size(0) != mask_.size(0)) throw std::invalid_argument("inpainting: batch size mismatch");
  const int64_t width = v.size(-1);
  mask_.select(1, t).narrow(1, first_column, width).fill_(true);
  values_.select(1, t).narrow(1, first_column, width).copy_(v);
  return *this;
}

Inpainting& Inpainting::setSample(int64_t b, int64_t t, int64_t first_column,
                                  const torch::Tensor& values) {
  requireShape("condition", t, 1, first_column, values.size(-1));
  if (b < 0 || b >= mask_.size(0)) throw std::invalid_argument("inpainting: sample out of range");
  mask_[b][t].narrow(0, first_column, values.size(-1)).fill_(true);
  values_[b][t].narrow(0, first_column, values.size(-1)).copy_(values);
  return *this;
}

torch::Tensor Inpainting::apply(const torch::Tensor& x) const {
  if (!mask_.defined()) return x;
  return torch::where(mask_, values_, x);
}

}  // namespace hmd_planner
