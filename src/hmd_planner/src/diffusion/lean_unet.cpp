#include "hmd_planner/diffusion/lean_unet.h"

#include <ATen/Parallel.h>
#include <c10/util/Half.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "hmd_planner/diffusion/lean_layers.h"
#include "hmd_planner/diffusion/lean_products.h"

namespace hmd_planner {
namespace {

using lean::affineMish;
using lean::applyDense;
using lean::loadBlock;
using lean::loadConv;
using lean::loadDense;
using lean::loadResidual;

// Products of at least this many multiply-adds split their rows over LibTorch's intra-op threads
// (torch::set_num_threads, which the planner node, the benches and the evaluation set per call):
// OpenMP's workers spin between regions, so a handoff costs a few microseconds, and below this
// size (about 10 us on one AVX2 core) it would eat what the second core buys.
constexpr int64_t kRowSplitMultiplyAdds = int64_t{1} << 18;
// Splits fall on multiples of four rows, so each part keeps whole row blocks of the kernels.
constexpr int kRowSplitAlignment = 4;

template <typename Weight, typename Kernel>
void rowSplitProduct(Kernel kernel, const Weight* w, const float* x, float* y, int rows,
                     int columns, int depth, ptrdiff_t y_stride) {
  const int64_t work = int64_t{rows} * columns * depth;
  const int parts = std::min(at::get_num_threads(), rows / (2 * kRowSplitAlignment));
  if (parts < 2 || work < kRowSplitMultiplyAdds || at::in_parallel_region()) {
    kernel(w, x, y, rows, columns, depth, y_stride);
    return;
  }
  const auto boundary = [&](int64_t part) {
    if (part == parts) return rows;
    return static_cast<int>(rows * part / parts) / kRowSplitAlignment * kRowSplitAlignment;
  };
  at::parallel_for(0, parts, 1, [&](int64_t begin, int64_t end) {
    for (int64_t part = begin; part < end; ++part) {
      const int first = boundary(part);
      const int last = boundary(part + 1);
      kernel(w + static_cast<ptrdiff_t>(first) * depth, x, y + first * y_stride, last - first,
             columns, depth, y_stride);
    }
  });
}

}  // namespace

void LeanUNet::Activation::resize(int c, int b, int l) {
  channels = c;
  batch = b;
  length = l;
  data.resize(static_cast<size_t>(c) * b * l);
}

bool LeanUNet::fasterThanEager(int64_t batch, int64_t length) const {
  const int64_t columns = batch * length;
  const lean::Products& kernels = lean::productsForThisCpu();
  if (kernels.float_weights != nullptr) return columns <= kernels.blocked_columns;
  const int widest =
      config_.base_dim * *std::max_element(config_.dim_mults.begin(), config_.dim_mults.end());
  return columns <= lean::kStreamingColumns || (columns <= 1024 && widest <= 128);
}

bool LeanUNet::cpuReadsHalves() { return lean::productsForThisCpu().half_weights != nullptr; }

const char* LeanUNet::kernels() { return lean::productsForThisCpu().instruction_set; }

int LeanUNet::Conv::outputLength(int length) const {
  if (transposed) return (length - 1) * stride - 2 * padding + kernel;
  return (length + 2 * padding - kernel) / stride + 1;
}

LeanUNet::LeanUNet(TemporalUNetImpl& net) : config_(net.config()), net_(net) {
  const lean::Parameters p = lean::parametersOf(net);
  const int k = config_.kernel_size;
  time1_ = loadDense(p, "time_mlp.0");
  time2_ = loadDense(p, "time_mlp.2");
  if (config_.num_levels > 0) {
    level1_ = loadDense(p, "level_mlp.0");
    level2_ = loadDense(p, "level_mlp.2");
  }
  const size_t levels = config_.dim_mults.size();
  for (size_t i = 0; i < levels; ++i) {
    const std::string name = "downs." + std::to_string(i);
    PathLevel level{loadResidual(p, name + ".first", k),
                    loadResidual(p, name + ".second", k),
                    i + 1 < levels,
                    {}};
    if (level.resample) level.resampler = loadConv(p, name + ".down", 2, 1);
    downs_.push_back(std::move(level));
  }
  mid1_ = loadResidual(p, "mid1", k);
  mid2_ = loadResidual(p, "mid2", k);
  for (size_t i = 0; i + 1 < levels; ++i) {
    const std::string name = "ups." + std::to_string(i);
    ups_.push_back({loadResidual(p, name + ".first", k), loadResidual(p, name + ".second", k), true,
                    loadConv(p, name + ".up", 2, 1, /*transposed=*/true)});
  }
  final_block_ = loadBlock(p, "final_block", k);
  final_conv_ = loadConv(p, "final_conv", 1, 0);
  if (!cpuReadsHalves()) return;
  std::vector<Conv*> convs = convolutions();
  for (Conv* c : convs) {
    c->half_weight.resize(c->weight.size());
    for (size_t i = 0; i < c->weight.size(); ++i) {
      const c10::Half half(c->weight[i]);
      if (static_cast<float>(half) != c->weight[i]) {
        for (Conv* undo : convs) undo->half_weight.clear();
        return;
      }
      c->half_weight[i] = half.x;
    }
  }
  half_weights_ = true;
}

std::vector<LeanUNet::Conv*> LeanUNet::convolutions() {
  std::vector<Conv*> convs;
  const auto addResidual = [&convs](Residual& r) {
    convs.push_back(&r.block1.conv);
    convs.push_back(&r.block2.conv);
    if (r.has_residual_conv) convs.push_back(&r.residual);
  };
  for (std::vector<PathLevel>* path : {&downs_, &ups_}) {
    for (PathLevel& level : *path) {
      addResidual(level.first);
      addResidual(level.second);
      if (level.resample) convs.push_back(&level.resampler);
    }
  }
  addResidual(mid1_);
  addResidual(mid2_);
  convs.push_back(&final_block_.conv);
  convs.push_back(&final_conv_);
  return convs;
}

void LeanUNet::conv(const Conv& c, const Activation& in, Activation& out, Workspace& w) const {
  const int batch = in.batch;
  const int length = in.length;
  const int out_length = c.outputLength(length);
  const int columns = batch * out_length;
  out.resize(c.out, batch, out_length);
  for (int o = 0; o < c.out; ++o) std::fill_n(out.row(o), columns, c.bias[o]);
  const int depth = c.depth;
  lean::im2col(c, in, w.columns);
  const lean::Products& kernels = lean::productsForThisCpu();
  if (kernels.float_weights != nullptr && columns <= kernels.blocked_columns) {
    if (half_weights_) {
      rowSplitProduct(kernels.half_weights, c.half_weight.data(), w.columns.data(), out.data.data(),
                      c.out, columns, depth, columns);
    } else {
      rowSplitProduct(kernels.float_weights, c.weight.data(), w.columns.data(), out.data.data(),
                      c.out, columns, depth, columns);
    }
  } else {
    lean::product(c.weight, w.columns.data(), out.data.data(), c.out, columns, depth, columns, 1);
  }
}

void LeanUNet::block(const Block& b, const Activation& in, Activation& out, Workspace& w) const {
  conv(b.conv, in, out, w);
  // GroupNorm over (channels of the group x positions) of each sample, then its affine and
  // Mish in one pass over the whole activation: per row of one sample the positions are too
  // few (7-28 at batch 1) for the vector loop, whose scalar tails took most of its time.
  const int groups = kGroupNormGroups;
  const int per_group = out.channels / groups;
  const int length = out.length;
  w.norm_scale.resize(out.data.size());
  w.norm_shift.resize(out.data.size());
  for (int s = 0; s < out.batch; ++s) {
    for (int g = 0; g < groups; ++g) {
      const lean::GroupStatistics stats = lean::groupStatistics(out, s, g * per_group, per_group);
      for (int c = g * per_group; c < (g + 1) * per_group; ++c) {
        const float scale = b.gamma[c] * stats.inv_std;
        const float shift = b.beta[c] - stats.mean * scale;
        const ptrdiff_t at = out.sample(c, s) - out.data.data();
        std::fill_n(w.norm_scale.begin() + at, length, scale);
        std::fill_n(w.norm_shift.begin() + at, length, shift);
      }
    }
  }
  lean::affineMishEach(out.data.data(), static_cast<int>(out.data.size()), w.norm_scale.data(),
                       w.norm_shift.data());
}

void LeanUNet::residual(const Residual& r, const Activation& in, Activation& out,
                        Workspace& w) const {
  const int batch = in.batch;
  const int length = in.length;
  block(r.block1, in, w.a, w);
  w.shift.resize(static_cast<size_t>(batch) * r.embed.out);
  applyDense(r.embed, w.embedding.data(), batch, w.shift.data());
  for (int c = 0; c < w.a.channels; ++c) {
    for (int s = 0; s < batch; ++s) {
      const float add = w.shift[s * r.embed.out + c];
      float* v = w.a.sample(c, s);
      for (int l = 0; l < length; ++l) v[l] += add;
    }
  }
  block(r.block2, w.a, out, w);
  if (r.has_residual_conv) {
    conv(r.residual, in, w.b, w);
    for (size_t i = 0; i < out.data.size(); ++i) out.data[i] += w.b.data[i];
  } else {
    for (size_t i = 0; i < out.data.size(); ++i) out.data[i] += in.data[i];
  }
}

void LeanUNet::embed(const torch::Tensor& t, const torch::Tensor& level, int batch,
                     Workspace& w) const {
  // The step's sinusoidal embedding and its MLP, the level's MLP on a one-hot input (a column
  // of the first layer), then the Mish every residual block applies.
  const int dim = config_.base_dim;
  const std::vector<float> sinusoid = lean::sinusoidalEmbedding(t, dim);
  w.hidden.resize(static_cast<size_t>(batch) * time1_.out);
  applyDense(time1_, sinusoid.data(), batch, w.hidden.data());
  affineMish(w.hidden.data(), static_cast<int>(w.hidden.size()), 1.0f, 0.0f);
  w.embedding.resize(static_cast<size_t>(batch) * dim);
  applyDense(time2_, w.hidden.data(), batch, w.embedding.data());
  if (config_.num_levels > 0) {
    const torch::Tensor levels = level.to(torch::kLong).contiguous();
    std::vector<float> one_hot(static_cast<size_t>(batch) * config_.num_levels, 0.0f);
    for (int s = 0; s < batch; ++s) {
      one_hot[static_cast<size_t>(s) * config_.num_levels + levels.data_ptr<int64_t>()[s] - 1] =
          1.0f;
    }
    applyDense(level1_, one_hot.data(), batch, w.hidden.data());
    affineMish(w.hidden.data(), static_cast<int>(w.hidden.size()), 1.0f, 0.0f);
    std::vector<float> level_embedding(static_cast<size_t>(batch) * dim);
    applyDense(level2_, w.hidden.data(), batch, level_embedding.data());
    for (size_t i = 0; i < w.embedding.size(); ++i) w.embedding[i] += level_embedding[i];
  }
  affineMish(w.embedding.data(), static_cast<int>(w.embedding.size()), 1.0f, 0.0f);
}

torch::Tensor LeanUNet::forward(const torch::Tensor& x, const torch::Tensor& t,
                                const torch::Tensor& level) const {
  net_.checkInput(x, level);
  const int batch = static_cast<int>(x.size(0));
  if (t.numel() != batch) {
    throw std::invalid_argument("unet: expected one diffusion step per sample");
  }
  Workspace w;
  w.skips.resize(downs_.size());
  embed(t, level, batch, w);
  lean::toActivation(x, w.h);
  for (size_t i = 0; i < downs_.size(); ++i) {
    residual(downs_[i].first, w.h, w.c, w);
    residual(downs_[i].second, w.c, w.skips[i], w);
    if (downs_[i].resample) {
      conv(downs_[i].resampler, w.skips[i], w.h, w);
    } else {
      w.h = w.skips[i];
    }
  }
  residual(mid1_, w.h, w.c, w);
  residual(mid2_, w.c, w.h, w);
  for (size_t i = 0; i < ups_.size(); ++i) {
    // Skips from the deepest level up (the first level's is never used, as in the eager
    // path); the path's state first, as torch::cat({h, skip}).
    const Activation& skip = w.skips[w.skips.size() - 1 - i];
    w.cat.resize(w.h.channels + skip.channels, batch, w.h.length);
    std::copy(w.h.data.begin(), w.h.data.end(), w.cat.data.begin());
    std::copy(skip.data.begin(), skip.data.end(), w.cat.data.begin() + w.h.data.size());
    residual(ups_[i].first, w.cat, w.c, w);
    residual(ups_[i].second, w.c, w.h, w);
    conv(ups_[i].resampler, w.h, w.c, w);
    std::swap(w.h, w.c);
  }
  block(final_block_, w.h, w.c, w);
  conv(final_conv_, w.c, w.h, w);
  return lean::toTensor(w.h);
}

}  // namespace hmd_planner
