#include "hmd_planner/diffusion/training_mish.h"

#include <ATen/Parallel.h>

#include "hmd_planner/diffusion/lean_layers.h"

namespace hmd_planner {
namespace {

// Values per parallel chunk: the activations of one training batch split over the intra-op
// threads as LibTorch's elementwise kernels split theirs.
constexpr int64_t kGrain = 32768;

class MishFunction : public torch::autograd::Function<MishFunction> {
 public:
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x) {
    const torch::Tensor in = x.contiguous();
    torch::Tensor out = in.clone();
    float* values = out.data_ptr<float>();
    at::parallel_for(0, out.numel(), kGrain, [&](int64_t begin, int64_t end) {
      lean::affineMish(values + begin, static_cast<int>(end - begin), 1.0f, 0.0f);
    });
    ctx->save_for_backward({in});
    return out;
  }

  static torch::autograd::tensor_list backward(torch::autograd::AutogradContext* ctx,
                                               torch::autograd::tensor_list grad_outputs) {
    const torch::Tensor in = ctx->get_saved_variables()[0];
    if (!grad_outputs[0].defined()) return {torch::Tensor()};
    const torch::Tensor grad_out = grad_outputs[0].contiguous();
    torch::Tensor grad_in = torch::empty_like(in);
    const float* u = in.data_ptr<float>();
    const float* g = grad_out.data_ptr<float>();
    float* d = grad_in.data_ptr<float>();
    at::parallel_for(0, in.numel(), kGrain, [&](int64_t begin, int64_t end) {
      lean::mishGradient(u + begin, g + begin, d + begin, static_cast<int>(end - begin));
    });
    return {grad_in};
  }
};

}  // namespace

torch::Tensor trainingMish(const torch::Tensor& x) {
  if (x.scalar_type() != torch::kFloat32 || !x.device().is_cpu()) return torch::mish(x);
  return MishFunction::apply(x);
}

}  // namespace hmd_planner
