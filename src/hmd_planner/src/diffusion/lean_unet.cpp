#include "hmd_planner/diffusion/lean_unet.h"

#include <ATen/Parallel.h>
#include <c10/util/Half.h>
#include <cblas.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>

#include "hmd_planner/diffusion/lean_products.h"

namespace hmd_planner {
namespace {

using Parameters = std::map<std::string, torch::Tensor>;

const torch::Tensor& find(const Parameters& p, const std::string& name) {
  const auto it = p.find(name);
  if (it == p.end()) throw std::logic_error("lean unet: the network has no parameter " + name);
  return it->second;
}

std::vector<float> copyOf(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return {c.data_ptr<float>(), c.data_ptr<float>() + c.numel()};
}

LeanUNet::Dense loadDense(const Parameters& p, const std::string& name) {
  const torch::Tensor& w = find(p, name + ".weight");
  return {static_cast<int>(w.size(1)), static_cast<int>(w.size(0)), copyOf(w),
          copyOf(find(p, name + ".bias"))};
}

// Conv1d weights are [out, in, k]: row-major they already are the [out][in * k] matrix.
// ConvTranspose1d weights are [in, out, k]; the gather form wants [out][in * k] too.
LeanUNet::Conv loadConv(const Parameters& p, const std::string& name, int stride, int padding,
                        bool transposed = false) {
  const torch::Tensor& w = find(p, name + ".weight");
  LeanUNet::Conv c;
  c.out = static_cast<int>(w.size(transposed ? 1 : 0));
  c.in = static_cast<int>(w.size(transposed ? 0 : 1));
  c.kernel = static_cast<int>(w.size(2));
  c.stride = stride;
  c.padding = padding;
  c.transposed = transposed;
  const std::vector<float> dense = copyOf(transposed ? w.permute({1, 0, 2}) : w);
  const int depth = c.in * c.kernel;
  c.depth = (depth + lean::kDepthAlignment - 1) / lean::kDepthAlignment * lean::kDepthAlignment;
  c.weight.assign(static_cast<size_t>(c.out) * c.depth, 0.0f);
  for (int o = 0; o < c.out; ++o) {
    std::copy_n(dense.begin() + static_cast<ptrdiff_t>(o) * depth, depth,
                c.weight.begin() + static_cast<ptrdiff_t>(o) * c.depth);
  }
  c.bias = copyOf(find(p, name + ".bias"));
  return c;
}

LeanUNet::Block loadBlock(const Parameters& p, const std::string& name, int kernel) {
  return {loadConv(p, name + ".conv", 1, kernel / 2), copyOf(find(p, name + ".norm.weight")),
          copyOf(find(p, name + ".norm.bias"))};
}

LeanUNet::Residual loadResidual(const Parameters& p, const std::string& name, int kernel) {
  LeanUNet::Residual r;
  r.block1 = loadBlock(p, name + ".block1", kernel);
  r.block2 = loadBlock(p, name + ".block2", kernel);
  r.embed = loadDense(p, name + ".embed");
  r.has_residual_conv = p.count(name + ".residual.weight") > 0;
  if (r.has_residual_conv) r.residual = loadConv(p, name + ".residual", 1, 0);
  return r;
}

// e^x for x in [-87, 20] to ~2e-7 relative: x = n ln2 + r with |r| <= ln2 / 2, a degree-6
// Taylor polynomial for e^r, and 2^n built in the exponent bits. Plain arithmetic, so that the
// loops calling it vectorise (libm's expf does not without -ffast-math).
inline float exponential(float x) {
  const float n = std::floor(x * 1.44269504f + 0.5f);
  const float r = (x - n * 0.693145752f) - n * 1.42860677e-6f;  // ln2 split in two
  float p = 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const int bits = (static_cast<int>(n) + 127) << 23;
  return p * __builtin_bit_cast(float, bits);
}

// v = mish(v * scale + shift) over n values, mish(x) = x tanh(softplus(x)) = x q / (q + 2)
// with q = e^x (e^x + 2): one exponential instead of exp, log1p and tanh; above 20 the factor
// is 1 to float precision (and q would overflow), below -87 the result is 0 to 1e-36. Cloned
// per instruction set like the products below.
__attribute__((target_clones("avx512f", "avx2", "default"))) void affineMish(float* v, int n,
                                                                             float scale,
                                                                             float shift) {
  for (int i = 0; i < n; ++i) {
    const float x = v[i] * scale + shift;
    const float e = exponential(std::max(std::min(x, 20.0f), -87.0f));
    const float q = e * (e + 2.0f);
    v[i] = x > 20.0f ? x : x * q / (q + 2.0f);
  }
}

// Below this many columns a product streams the weights once through our own dot-product
// kernel; above it, OpenBLAS's sgemm (which repacks the weights on every call) is faster. This
// is the portable kernel, for the embeddings' small layers and CPUs without AVX2 and FMA.
constexpr int kStreamingColumns = 48;

// y[o * y_stride + n * y_step] += sum_k w[o][k] x[n][k] for o < rows, n < columns: weights row
// by row against four columns at a time, sixteen partial sums per column so that the compiler
// vectorises without reassociating. Cloned per instruction set and picked at load time (ifunc),
// so one binary runs AVX-512 here and stays portable.
__attribute__((target_clones("avx512f", "avx2", "default"))) void streamProduct(
    const float* w, const float* x, float* y, int rows, int columns, int depth, ptrdiff_t y_stride,
    ptrdiff_t y_step) {
  constexpr int kLanes = 16;
  const int vector_depth = depth / kLanes * kLanes;
  for (int o = 0; o < rows; ++o) {
    const float* wr = w + static_cast<size_t>(o) * depth;
    float* yr = y + static_cast<size_t>(o) * y_stride;
    int n = 0;
    for (; n + 4 <= columns; n += 4) {
      const float* x0 = x + static_cast<size_t>(n) * depth;
      const float* x1 = x0 + depth;
      const float* x2 = x1 + depth;
      const float* x3 = x2 + depth;
      float a0[kLanes] = {};
      float a1[kLanes] = {};
      float a2[kLanes] = {};
      float a3[kLanes] = {};
      for (int k = 0; k < vector_depth; k += kLanes) {
        for (int j = 0; j < kLanes; ++j) {
          const float wv = wr[k + j];
          a0[j] += wv * x0[k + j];
          a1[j] += wv * x1[k + j];
          a2[j] += wv * x2[k + j];
          a3[j] += wv * x3[k + j];
        }
      }
      float s0 = 0.0f;
      float s1 = 0.0f;
      float s2 = 0.0f;
      float s3 = 0.0f;
      for (int j = 0; j < kLanes; ++j) {
        s0 += a0[j];
        s1 += a1[j];
        s2 += a2[j];
        s3 += a3[j];
      }
      for (int k = vector_depth; k < depth; ++k) {
        s0 += wr[k] * x0[k];
        s1 += wr[k] * x1[k];
        s2 += wr[k] * x2[k];
        s3 += wr[k] * x3[k];
      }
      yr[n * y_step] += s0;
      yr[(n + 1) * y_step] += s1;
      yr[(n + 2) * y_step] += s2;
      yr[(n + 3) * y_step] += s3;
    }
    for (; n < columns; ++n) {
      const float* xn = x + static_cast<size_t>(n) * depth;
      float a[kLanes] = {};
      for (int k = 0; k < vector_depth; k += kLanes) {
        for (int j = 0; j < kLanes; ++j) a[j] += wr[k + j] * xn[k + j];
      }
      float sum = 0.0f;
      for (int j = 0; j < kLanes; ++j) sum += a[j];
      for (int k = vector_depth; k < depth; ++k) sum += wr[k] * xn[k];
      yr[n * y_step] += sum;
    }
  }
}

// y += W x^T: W [rows][depth], x [columns][depth] (one row per column of y), y [rows][columns]
// with row stride y_stride and column step y_step.
void product(const std::vector<float>& w, const float* x, float* y, int rows, int columns,
             int depth, ptrdiff_t y_stride, ptrdiff_t y_step) {
  if (columns <= kStreamingColumns) {
    streamProduct(w.data(), x, y, rows, columns, depth, y_stride, y_step);
  } else if (y_step == 1) {
    cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, rows, columns, depth, 1.0f, w.data(),
                depth, x, depth, 1.0f, y, y_stride);
  } else {  // y transposed: y^T [columns][rows] += x W^T
    cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, columns, rows, depth, 1.0f, x, depth,
                w.data(), depth, 1.0f, y, y_step);
  }
}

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

// y = W x + b for every sample: W [out][in], x [batch][in], y [batch][out].
void applyDense(const LeanUNet::Dense& d, const float* x, int batch, float* y) {
  for (int b = 0; b < batch; ++b) {
    std::copy(d.bias.begin(), d.bias.end(), y + static_cast<ptrdiff_t>(b) * d.out);
  }
  product(d.weight, x, y, d.out, batch, d.in, 1, d.out);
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
  return columns <= kStreamingColumns || (columns <= 1024 && widest <= 128);
}

bool LeanUNet::cpuReadsHalves() { return lean::productsForThisCpu().half_weights != nullptr; }

const char* LeanUNet::kernels() { return lean::productsForThisCpu().instruction_set; }

int LeanUNet::Conv::outputLength(int length) const {
  if (transposed) return (length - 1) * stride - 2 * padding + kernel;
  return (length + 2 * padding - kernel) / stride + 1;
}

LeanUNet::LeanUNet(TemporalUNetImpl& net) : config_(net.config()), net_(net) {
  Parameters p;
  for (const auto& item : net.named_parameters()) p[item.key()] = item.value();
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
  // im2col, one row per output position: entry (i, j) is the input of channel i that kernel
  // tap j sees there (zero outside the sequence); a transposed convolution gathers x[i] into
  // y[o] where o = i * stride - padding + j.
  const int depth = c.depth;
  w.columns.assign(static_cast<size_t>(columns) * depth, 0.0f);
  for (int b = 0; b < batch; ++b) {
    for (int o = 0; o < out_length; ++o) {
      float* col = w.columns.data() + static_cast<size_t>(b * out_length + o) * depth;
      for (int j = 0; j < c.kernel; ++j) {
        int at = -1;
        if (!c.transposed) {
          at = o * c.stride + j - c.padding;
        } else {
          const int scaled = o + c.padding - j;
          if (scaled >= 0 && scaled % c.stride == 0) at = scaled / c.stride;
        }
        if (at < 0 || at >= length) continue;
        const float* src = in.data.data() + static_cast<ptrdiff_t>(b) * length + at;
        const size_t channel_stride = static_cast<size_t>(batch) * length;
        for (int i = 0; i < c.in; ++i) col[i * c.kernel + j] = src[i * channel_stride];
      }
    }
  }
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
    product(c.weight, w.columns.data(), out.data.data(), c.out, columns, depth, columns, 1);
  }
}

void LeanUNet::block(const Block& b, const Activation& in, Activation& out, Workspace& w) const {
  conv(b.conv, in, out, w);
  // GroupNorm over (channels of the group x positions) of each sample, its affine, then
  // Mish, in one pass over the data after the statistics.
  const int groups = kGroupNormGroups;
  const int per_group = out.channels / groups;
  const int length = out.length;
  const double count = static_cast<double>(per_group) * length;
  for (int s = 0; s < out.batch; ++s) {
    for (int g = 0; g < groups; ++g) {
      double sum = 0.0;
      double square = 0.0;
      for (int c = g * per_group; c < (g + 1) * per_group; ++c) {
        const float* v = out.sample(c, s);
        for (int l = 0; l < length; ++l) {
          sum += v[l];
          square += static_cast<double>(v[l]) * v[l];
        }
      }
      const double mean = sum / count;
      const double variance = std::max(0.0, square / count - mean * mean);
      const float inv_std = static_cast<float>(1.0 / std::sqrt(variance + 1e-5));
      for (int c = g * per_group; c < (g + 1) * per_group; ++c) {
        const float scale = b.gamma[c] * inv_std;
        const float shift = b.beta[c] - static_cast<float>(mean) * scale;
        affineMish(out.sample(c, s), length, scale, shift);
      }
    }
  }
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
  // The eager path's sinusoidal step embedding (sin half first), its MLP, the level's MLP on a
  // one-hot input (a column of the first layer), then the Mish every residual block applies.
  const int dim = config_.base_dim;
  const int half = dim / 2;
  const double scale = std::log(10000.0) / (half - 1);
  const torch::Tensor steps = t.to(torch::kFloat32).contiguous();
  std::vector<float> sinusoid(static_cast<size_t>(batch) * dim);
  for (int s = 0; s < batch; ++s) {
    const float step = steps.data_ptr<float>()[s];
    for (int i = 0; i < half; ++i) {
      const float arg = step * std::exp(static_cast<float>(i) * static_cast<float>(-scale));
      sinusoid[s * dim + i] = std::sin(arg);
      sinusoid[s * dim + half + i] = std::cos(arg);
    }
  }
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
  const int length = static_cast<int>(x.size(1));
  const int channels = config_.transition_dim;
  if (t.numel() != batch) {
    throw std::invalid_argument("unet: expected one diffusion step per sample");
  }
  Workspace w;
  w.skips.resize(downs_.size());
  embed(t, level, batch, w);
  const torch::Tensor input = x.to(torch::kFloat32).contiguous();
  const float* src = input.data_ptr<float>();
  w.h.resize(channels, batch, length);
  for (int s = 0; s < batch; ++s) {
    for (int l = 0; l < length; ++l) {
      for (int c = 0; c < channels; ++c) {
        w.h.row(c)[s * length + l] = src[(static_cast<size_t>(s) * length + l) * channels + c];
      }
    }
  }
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
  torch::Tensor out = torch::empty({batch, length, channels}, torch::kFloat32);
  float* dst = out.data_ptr<float>();
  for (int s = 0; s < batch; ++s) {
    for (int l = 0; l < length; ++l) {
      for (int c = 0; c < channels; ++c) {
        dst[(static_cast<size_t>(s) * length + l) * channels + c] = w.h.row(c)[s * length + l];
      }
    }
  }
  return out;
}

}  // namespace hmd_planner
