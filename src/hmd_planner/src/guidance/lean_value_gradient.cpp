#include "hmd_planner/guidance/lean_value_gradient.h"

#include <cblas.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "hmd_planner/diffusion/lean_layers.h"

namespace hmd_planner {
namespace {

using Activation = LeanUNet::Activation;

// Batch x horizon up to which the lean gradient measured faster than autograd
// (hmd_diffusion_bench's value_gradient rows, docs/throughput.md): 2.6x at 16 x 8 (the locomotion
// rows' guided levels), 1.4x at 64 x 8, but 0.86x at 16 x 32 and 64 x 32, where LibTorch's
// convolutions over longer windows are efficient enough to pay for its dispatch.
constexpr int64_t kFasterUpToColumns = 256;

// What a Conv1d -> GroupNorm -> Mish block's backward needs from its forward.
struct BlockTape {
  Activation normalized;       // GroupNorm's output before its affine
  Activation pre_activation;   // the affine's output, Mish's input
  std::vector<float> inv_std;  // [sample][group]
};

struct ResidualTape {
  BlockTape block1;
  BlockTape block2;
};

struct Buffers {
  std::vector<float> columns;
  std::vector<float> shift;
};

void convForward(const LeanUNet::Conv& c, const Activation& in, Activation& out, Buffers& w) {
  const int columns = in.batch * c.outputLength(in.length);
  out.resize(c.out, in.batch, c.outputLength(in.length));
  for (int o = 0; o < c.out; ++o) std::fill_n(out.row(o), columns, c.bias[o]);
  lean::im2col(c, in, w.columns);
  lean::product(c.weight, w.columns.data(), out.data.data(), c.out, columns, c.depth, columns, 1);
}

// d_in += the convolution's input gradient for output gradient d_out: the im2col columns'
// gradient d_out^T W, added back where each column entry was read from.
void convBackward(const LeanUNet::Conv& c, const Activation& d_out, Activation& d_in, Buffers& w) {
  const int columns = d_out.batch * d_out.length;
  w.columns.resize(static_cast<size_t>(columns) * c.depth);
  cblas_sgemm(CblasRowMajor, CblasTrans, CblasNoTrans, columns, c.depth, c.out, 1.0f,
              d_out.data.data(), columns, c.weight.data(), c.depth, 0.0f, w.columns.data(),
              c.depth);
  lean::addColumnsBack(c, w.columns, d_in);
}

void blockForward(const LeanUNet::Block& b, const Activation& in, Activation& out, BlockTape& tape,
                  Buffers& w) {
  convForward(b.conv, in, out, w);
  const int groups = kGroupNormGroups;
  const int per_group = out.channels / groups;
  const int length = out.length;
  tape.normalized.resize(out.channels, out.batch, length);
  tape.pre_activation.resize(out.channels, out.batch, length);
  tape.inv_std.resize(static_cast<size_t>(out.batch) * groups);
  for (int s = 0; s < out.batch; ++s) {
    for (int g = 0; g < groups; ++g) {
      const lean::GroupStatistics stats = lean::groupStatistics(out, s, g * per_group, per_group);
      tape.inv_std[static_cast<size_t>(s) * groups + g] = stats.inv_std;
      for (int c = g * per_group; c < (g + 1) * per_group; ++c) {
        float* v = out.sample(c, s);
        float* normalized = tape.normalized.sample(c, s);
        float* pre = tape.pre_activation.sample(c, s);
        for (int l = 0; l < length; ++l) {
          normalized[l] = (v[l] - stats.mean) * stats.inv_std;
          pre[l] = b.gamma[c] * normalized[l] + b.beta[c];
          v[l] = pre[l];
        }
      }
    }
  }
  // One pass over the block: its rows of one sample (4-8 positions) are too short for the
  // vector loop.
  lean::affineMish(out.data.data(), static_cast<int>(out.data.size()), 1.0f, 0.0f);
}

// d_in += the block's input gradient for output gradient d_out. Per sample and group of N
// values, GroupNorm's backward is inv_std (dn - mean(dn) - n mean(dn n)) for the normalised
// values n and their gradient dn = d_out mish'(pre) gamma.
void blockBackward(const LeanUNet::Block& b, const BlockTape& tape, const Activation& d_out,
                   Activation& d_in, Buffers& w) {
  const int groups = kGroupNormGroups;
  const int per_group = d_out.channels / groups;
  const int length = d_out.length;
  const float count = static_cast<float>(per_group * length);
  Activation d_conv;
  d_conv.resize(d_out.channels, d_out.batch, length);
  // Mish's derivative at every pre-activation in one vectorised pass (laid out as d_conv).
  lean::mishDerivatives(tape.pre_activation.data.data(), d_conv.data.data(),
                        static_cast<int>(d_conv.data.size()));
  for (int s = 0; s < d_out.batch; ++s) {
    for (int g = 0; g < groups; ++g) {
      float sum = 0.0f;
      float sum_normalized = 0.0f;
      for (int c = g * per_group; c < (g + 1) * per_group; ++c) {
        const float* dy = d_out.sample(c, s);
        const float* normalized = tape.normalized.sample(c, s);
        float* dn = d_conv.sample(c, s);  // holds mish'(pre) until this pass
        for (int l = 0; l < length; ++l) {
          dn[l] = dy[l] * dn[l] * b.gamma[c];
          sum += dn[l];
          sum_normalized += dn[l] * normalized[l];
        }
      }
      const float mean = sum / count;
      const float mean_normalized = sum_normalized / count;
      const float inv_std = tape.inv_std[static_cast<size_t>(s) * groups + g];
      for (int c = g * per_group; c < (g + 1) * per_group; ++c) {
        const float* normalized = tape.normalized.sample(c, s);
        float* dn = d_conv.sample(c, s);
        for (int l = 0; l < length; ++l) {
          dn[l] = inv_std * (dn[l] - mean - normalized[l] * mean_normalized);
        }
      }
    }
  }
  convBackward(b.conv, d_conv, d_in, w);
}

// out = block2(block1(in) + embed(mish(embedding))) + (a 1x1 convolution of) in.
void residualForward(const LeanUNet::Residual& r, const Activation& in,
                     const std::vector<float>& mish_embedding, Activation& out, ResidualTape& tape,
                     Buffers& w) {
  Activation a;
  blockForward(r.block1, in, a, tape.block1, w);
  w.shift.resize(static_cast<size_t>(in.batch) * r.embed.out);
  lean::applyDense(r.embed, mish_embedding.data(), in.batch, w.shift.data());
  for (int c = 0; c < a.channels; ++c) {
    for (int s = 0; s < a.batch; ++s) {
      const float add = w.shift[static_cast<size_t>(s) * r.embed.out + c];
      float* v = a.sample(c, s);
      for (int l = 0; l < a.length; ++l) v[l] += add;
    }
  }
  blockForward(r.block2, a, out, tape.block2, w);
  if (r.has_residual_conv) {
    Activation skip;
    convForward(r.residual, in, skip, w);
    for (size_t i = 0; i < out.data.size(); ++i) out.data[i] += skip.data[i];
  } else {
    for (size_t i = 0; i < out.data.size(); ++i) out.data[i] += in.data[i];
  }
}

// The input gradient of residualForward, d_out back to an activation of `in_channels`.
Activation residualBackward(const LeanUNet::Residual& r, const ResidualTape& tape,
                            const Activation& d_out, int in_channels, Buffers& w) {
  Activation d_middle;  // the gradient of block1's output (the shift does not depend on in)
  d_middle.resize(r.block1.conv.out, d_out.batch, d_out.length);
  blockBackward(r.block2, tape.block2, d_out, d_middle, w);
  Activation d_in;
  d_in.resize(in_channels, d_out.batch, d_out.length);
  blockBackward(r.block1, tape.block1, d_middle, d_in, w);
  if (r.has_residual_conv) {
    convBackward(r.residual, d_out, d_in, w);
  } else {
    for (size_t i = 0; i < d_in.data.size(); ++i) d_in.data[i] += d_out.data[i];
  }
  return d_in;
}

// The input gradient of a convolution whose input had `channels` x `length` per sample.
Activation convInputGradient(const LeanUNet::Conv& c, const Activation& d_out, int channels,
                             int length, Buffers& w) {
  Activation d_in;
  d_in.resize(channels, d_out.batch, length);
  convBackward(c, d_out, d_in, w);
  return d_in;
}

}  // namespace

LeanValueGradient::LeanValueGradient(ValueFunctionImpl& value)
    : config_(value.config()), value_(value) {
  const lean::Parameters p = lean::parametersOf(value);
  const int k = config_.kernel_size;
  time1_ = lean::loadDense(p, "time_mlp.0");
  time2_ = lean::loadDense(p, "time_mlp.2");
  for (size_t i = 0; i < config_.dim_mults.size(); ++i) {
    const std::string name = "blocks." + std::to_string(i);
    levels_.push_back({lean::loadResidual(p, name + ".first", k),
                       lean::loadResidual(p, name + ".second", k),
                       lean::loadConv(p, name + ".down", 2, 1)});
  }
  mid1_ = lean::loadResidual(p, "mid1", k);
  mid_down1_ = lean::loadConv(p, "mid_down1", 2, 1);
  mid2_ = lean::loadResidual(p, "mid2", k);
  mid_down2_ = lean::loadConv(p, "mid_down2", 2, 1);
  final1_ = lean::loadDense(p, "final.0");
  final2_ = lean::loadDense(p, "final.2");
}

bool LeanValueGradient::fasterThanAutograd(int64_t batch) const {
  return batch * config_.horizon <= kFasterUpToColumns;
}

LeanValueGradient::Result LeanValueGradient::evaluate(const torch::Tensor& x,
                                                      const torch::Tensor& t) const {
  value_.checkInput(x, t);
  const int batch = static_cast<int>(x.size(0));
  const int dim = config_.base_dim;
  Buffers w;

  // The step's embedding e: the blocks take mish(e), the final MLP e itself.
  const std::vector<float> sinusoid = lean::sinusoidalEmbedding(t, dim);
  std::vector<float> hidden(static_cast<size_t>(batch) * time1_.out);
  lean::applyDense(time1_, sinusoid.data(), batch, hidden.data());
  lean::affineMish(hidden.data(), static_cast<int>(hidden.size()), 1.0f, 0.0f);
  std::vector<float> embedding(static_cast<size_t>(batch) * dim);
  lean::applyDense(time2_, hidden.data(), batch, embedding.data());
  std::vector<float> mish_embedding = embedding;
  lean::affineMish(mish_embedding.data(), static_cast<int>(mish_embedding.size()), 1.0f, 0.0f);

  // Forward, keeping each residual's tape and each downsampling's input shape.
  struct LevelTape {
    ResidualTape first, second;
    int channels = 0;  // the level's input channels
    int length = 0;    // the downsampling's input length
  };
  std::vector<LevelTape> tapes(levels_.size());
  Activation h;
  lean::toActivation(x, h);
  Activation scratch;
  for (size_t i = 0; i < levels_.size(); ++i) {
    tapes[i].channels = h.channels;
    residualForward(levels_[i].first, h, mish_embedding, scratch, tapes[i].first, w);
    residualForward(levels_[i].second, scratch, mish_embedding, h, tapes[i].second, w);
    tapes[i].length = h.length;
    convForward(levels_[i].down, h, scratch, w);
    std::swap(h, scratch);
  }
  const int mid_channels = h.channels;
  const int mid1_length = h.length;
  ResidualTape mid1_tape;
  ResidualTape mid2_tape;
  residualForward(mid1_, h, mish_embedding, scratch, mid1_tape, w);
  convForward(mid_down1_, scratch, h, w);
  const int mid2_channels = h.channels;
  const int mid2_length = h.length;
  residualForward(mid2_, h, mish_embedding, scratch, mid2_tape, w);
  const int last_channels = scratch.channels;
  convForward(mid_down2_, scratch, h, w);

  // The final MLP on [features (channel-major, as flatten(1)), e].
  const int features = h.channels * h.length;
  const int inputs = features + dim;
  std::vector<float> head_input(static_cast<size_t>(batch) * inputs);
  for (int s = 0; s < batch; ++s) {
    float* row = head_input.data() + static_cast<size_t>(s) * inputs;
    for (int c = 0; c < h.channels; ++c) {
      std::copy_n(h.sample(c, s), h.length, row + static_cast<ptrdiff_t>(c) * h.length);
    }
    std::copy_n(embedding.data() + static_cast<size_t>(s) * dim, dim, row + features);
  }
  std::vector<float> pre(static_cast<size_t>(batch) * final1_.out);
  lean::applyDense(final1_, head_input.data(), batch, pre.data());
  std::vector<float> activated = pre;
  lean::affineMish(activated.data(), static_cast<int>(activated.size()), 1.0f, 0.0f);
  torch::Tensor values = torch::empty({batch}, torch::kFloat32);
  lean::applyDense(final2_, activated.data(), batch, values.data_ptr<float>());

  // Backward from dV/dV = 1 per sample: through the MLP to the features, then the down path
  // in reverse.
  std::vector<float> d_pre(pre.size());
  lean::mishDerivatives(pre.data(), d_pre.data(), static_cast<int>(pre.size()));
  for (int s = 0; s < batch; ++s) {
    for (int j = 0; j < final1_.out; ++j) {
      d_pre[static_cast<size_t>(s) * final1_.out + j] *= final2_.weight[j];
    }
  }
  std::vector<float> d_input(static_cast<size_t>(batch) * inputs);
  cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, batch, inputs, final1_.out, 1.0f,
              d_pre.data(), final1_.out, final1_.weight.data(), inputs, 0.0f, d_input.data(),
              inputs);
  Activation d_h;
  d_h.resize(h.channels, batch, h.length);
  for (int s = 0; s < batch; ++s) {
    const float* row = d_input.data() + static_cast<size_t>(s) * inputs;
    for (int c = 0; c < h.channels; ++c) {
      std::copy_n(row + static_cast<ptrdiff_t>(c) * h.length, h.length, d_h.sample(c, s));
    }
  }
  d_h = convInputGradient(mid_down2_, d_h, last_channels, mid2_length, w);
  d_h = residualBackward(mid2_, mid2_tape, d_h, mid2_channels, w);
  d_h = convInputGradient(mid_down1_, d_h, mid1_.block2.conv.out, mid1_length, w);
  d_h = residualBackward(mid1_, mid1_tape, d_h, mid_channels, w);
  for (size_t i = levels_.size(); i-- > 0;) {
    d_h = convInputGradient(levels_[i].down, d_h, levels_[i].second.block2.conv.out,
                            tapes[i].length, w);
    d_h = residualBackward(levels_[i].second, tapes[i].second, d_h,
                           levels_[i].first.block2.conv.out, w);
    d_h = residualBackward(levels_[i].first, tapes[i].first, d_h, tapes[i].channels, w);
  }
  return {values, lean::toTensor(d_h)};
}

}  // namespace hmd_planner
