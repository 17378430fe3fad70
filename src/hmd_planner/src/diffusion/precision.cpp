#include "hmd_planner/diffusion/precision.h"

#include <fstream>
#include <stdexcept>
#include <vector>

namespace hmd_planner {
namespace {

namespace F = torch::nn::functional;

torch::Tensor toBf16(const torch::Tensor& t) { return t.to(torch::kBFloat16); }

}  // namespace

Precision parsePrecision(const std::string& text, const std::string& where) {
  if (text == "fp32") return Precision::kFloat32;
  if (text == "bf16") return Precision::kBFloat16;
  throw std::invalid_argument(where + ": expected precision fp32 or bf16, got '" + text + "'");
}

bool cpuHasNativeBf16() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string word;
  while (cpuinfo >> word) {
    if (word == "avx512_bf16" || word == "amx_bf16") return true;
  }
  return false;
}

const char* precisionName(Precision precision) {
  return precision == Precision::kBFloat16 ? "bf16" : "fp32";
}

torch::Tensor applyConv1d(torch::nn::Conv1dImpl& conv, const torch::Tensor& x,
                          Precision precision) {
  if (precision == Precision::kFloat32) return conv.forward(x);
  const auto& options = conv.options;
  const auto padding = c10::get<torch::ExpandingArray<1>>(options.padding());
  return torch::conv1d(toBf16(x), toBf16(conv.weight), toBf16(conv.bias), options.stride(), padding,
                       options.dilation(), options.groups())
      .to(torch::kFloat32);
}

torch::Tensor applyConvTranspose1d(torch::nn::ConvTranspose1dImpl& conv, const torch::Tensor& x,
                                   Precision precision) {
  const auto& options = conv.options;
  const int64_t stride = (*options.stride())[0];
  const int64_t kernel = (*options.kernel_size())[0];
  const int64_t padding = (*c10::get<torch::ExpandingArray<1>>(options.padding()))[0];
  const bool plain = (*options.dilation())[0] == 1 && options.groups() == 1 &&
                     (*options.output_padding())[0] == 0 && padding <= kernel - 1;
  if (precision == Precision::kFloat32 || !plain) return conv.forward(x);
  // LibTorch 1.13's bfloat16 conv_transpose1d on CPU computes a strided forward convolution
  // (7 states in, 3 out, where 14 are due), so the transposed convolution runs as what it is: a
  // convolution of the zero-stuffed input with the flipped, transposed kernel.
  const int64_t length = x.size(2);
  torch::Tensor stuffed = x.to(torch::kBFloat16);
  if (stride > 1) {
    std::vector<torch::Tensor> phases{stuffed};
    for (int64_t i = 1; i < stride; ++i) phases.push_back(torch::zeros_like(stuffed));
    stuffed = torch::stack(phases, -1)
                  .reshape({x.size(0), x.size(1), length * stride})
                  .narrow(2, 0, (length - 1) * stride + 1);
  }
  const torch::Tensor weight = toBf16(conv.weight.transpose(0, 1).flip({2}));
  return torch::conv1d(stuffed, weight, toBf16(conv.bias), 1, kernel - 1 - padding)
      .to(torch::kFloat32);
}

torch::Tensor applyLinear(torch::nn::LinearImpl& linear, const torch::Tensor& x,
                          Precision precision) {
  if (precision == Precision::kFloat32) return linear.forward(x);
  return F::linear(toBf16(x), toBf16(linear.weight), toBf16(linear.bias)).to(torch::kFloat32);
}

void roundParametersToFloat16(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  for (torch::Tensor& p : module.parameters()) p.copy_(p.to(torch::kHalf).to(torch::kFloat32));
}

}  // namespace hmd_planner
