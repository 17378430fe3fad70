#include "hmd_planner/diffusion/lean_layers.h"

#include <c10/util/Half.h>
#include <cblas.h>

#include <algorithm>
#include <stdexcept>

#include "hmd_planner/diffusion/lean_products.h"

namespace hmd_planner::lean {
namespace {

const torch::Tensor& find(const Parameters& p, const std::string& name) {
  const auto it = p.find(name);
  if (it == p.end()) throw std::logic_error("lean unet: the network has no parameter " + name);
  return it->second;
}

std::vector<float> copyOf(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return {c.data_ptr<float>(), c.data_ptr<float>() + c.numel()};
}

// The portable product kernel, for the embeddings' small layers and CPUs without AVX2 and FMA:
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

// Calls visit(b, o, j, at) for every output position o of sample b and kernel tap j that reads
// input position `at` inside the sequence; a transposed convolution gathers x[i] into y[o]
// where o = i * stride - padding + j.
template <typename Visit>
void forEachTap(const LeanUNet::Conv& c, int batch, int length, Visit visit) {
  const int out_length = c.outputLength(length);
  for (int b = 0; b < batch; ++b) {
    for (int o = 0; o < out_length; ++o) {
      for (int j = 0; j < c.kernel; ++j) {
        int at = -1;
        if (!c.transposed) {
          at = o * c.stride + j - c.padding;
        } else {
          const int scaled = o + c.padding - j;
          if (scaled >= 0 && scaled % c.stride == 0) at = scaled / c.stride;
        }
        if (at >= 0 && at < length) visit(b, o, j, at);
      }
    }
  }
}

// The taps of a forward convolution's output position o that read inside a sequence of `length`:
// they read input positions first + j for j in [lo, hi).
struct TapRun {
  int first;
  int lo;
  int hi;
};

TapRun tapRun(const LeanUNet::Conv& c, int length, int o) {
  const int first = o * c.stride - c.padding;
  return {first, std::max(0, -first), std::min(c.kernel, length - first)};
}

// col[i * taps + j] = src[i * channel_stride + j] for i < channels, j < taps. Inlined into
// copyTaps' cases, the shipped kernel sizes get a fixed trip count (as std::copy_n, every
// channel's few values were a call to memmove: 7% of a replanning decision).
__attribute__((always_inline)) inline void copyTapRuns(const float* src, size_t channel_stride,
                                                       int channels, int taps, float* col) {
  for (int i = 0; i < channels; ++i) {
    for (int j = 0; j < taps; ++j) col[i * taps + j] = src[i * channel_stride + j];
  }
}

void copyTaps(const float* src, size_t channel_stride, int channels, int taps, float* col) {
  switch (taps) {
    case 5:
      return copyTapRuns(src, channel_stride, channels, 5, col);
    case 3:
      return copyTapRuns(src, channel_stride, channels, 3, col);
    case 1:
      return copyTapRuns(src, channel_stride, channels, 1, col);
    default:
      return copyTapRuns(src, channel_stride, channels, taps, col);
  }
}

}  // namespace

Parameters parametersOf(torch::nn::Module& module) {
  Parameters p;
  for (const auto& item : module.named_parameters()) p[item.key()] = item.value();
  return p;
}

LeanUNet::Dense loadDense(const Parameters& p, const std::string& name) {
  const torch::Tensor& w = find(p, name + ".weight");
  return {static_cast<int>(w.size(1)), static_cast<int>(w.size(0)), copyOf(w),
          copyOf(find(p, name + ".bias"))};
}

// Conv1d weights are [out, in, k]: row-major they already are the [out][in * k] matrix.
// ConvTranspose1d weights are [in, out, k]; the gather form wants [out][in * k] too.
LeanUNet::Conv loadConv(const Parameters& p, const std::string& name, int stride, int padding,
                        bool transposed) {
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
  c.depth = (depth + kDepthAlignment - 1) / kDepthAlignment * kDepthAlignment;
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

// mish(x) = x tanh(softplus(x)) = x q / (q + 2) with q = e^x (e^x + 2): one exponential
// instead of exp, log1p and tanh; above 20 the factor is 1 to float precision (and q would
// overflow), below -87 the result is 0 to 1e-36.
namespace {
float mish(float x) {
  const float e = exponential(std::max(std::min(x, 20.0f), -87.0f));
  const float q = e * (e + 2.0f);
  return x > 20.0f ? x : x * q / (q + 2.0f);
}
}  // namespace

// Cloned per instruction set like streamProduct.
__attribute__((target_clones("avx512f", "avx2", "default"))) void affineMish(float* v, int n,
                                                                             float scale,
                                                                             float shift) {
  for (int i = 0; i < n; ++i) v[i] = mish(v[i] * scale + shift);
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void affineMishEach(
    float* v, int n, const float* scale, const float* shift) {
  for (int i = 0; i < n; ++i) v[i] = mish(v[i] * scale[i] + shift[i]);
}

// d mish(u) / du = tanh(softplus(u)) + u sech^2(softplus(u)) sigmoid(u), with e = e^u:
// tanh(softplus(u)) = q / (q + 2) for q = e (e + 2) and sigmoid(u) = e / (1 + e). Above 20 it
// is 1 to float precision (and q would overflow), as for mish.
namespace {
float mishDerivative(float x) {
  const float e = exponential(std::max(std::min(x, 20.0f), -87.0f));
  const float q = e * (e + 2.0f);
  const float tanh_softplus = q / (q + 2.0f);
  const float derivative =
      tanh_softplus + x * (1.0f - tanh_softplus * tanh_softplus) * e / (1.0f + e);
  return x > 20.0f ? 1.0f : derivative;
}
}  // namespace

__attribute__((target_clones("avx512f", "avx2", "default"))) void mishDerivatives(const float* u,
                                                                                  float* d, int n) {
  for (int i = 0; i < n; ++i) d[i] = mishDerivative(u[i]);
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void mishGradient(
    const float* u, const float* grad_out, float* grad_in, int n) {
  for (int i = 0; i < n; ++i) grad_in[i] = grad_out[i] * mishDerivative(u[i]);
}

std::vector<float> sinusoidalEmbedding(const torch::Tensor& t, int dim) {
  const int half = dim / 2;
  const double scale = std::log(10000.0) / (half - 1);
  const torch::Tensor steps = t.to(torch::kFloat32).contiguous();
  const int batch = static_cast<int>(steps.numel());
  std::vector<float> sinusoid(static_cast<size_t>(batch) * dim);
  for (int s = 0; s < batch; ++s) {
    const float step = steps.data_ptr<float>()[s];
    for (int i = 0; i < half; ++i) {
      const float arg = step * std::exp(static_cast<float>(i) * static_cast<float>(-scale));
      sinusoid[s * dim + i] = std::sin(arg);
      sinusoid[s * dim + half + i] = std::cos(arg);
    }
  }
  return sinusoid;
}

GroupStatistics groupStatistics(const LeanUNet::Activation& a, int s, int first, int count) {
  double sum = 0.0;
  double square = 0.0;
  for (int c = first; c < first + count; ++c) {
    const float* v = a.sample(c, s);
    for (int l = 0; l < a.length; ++l) {
      sum += v[l];
      square += static_cast<double>(v[l]) * v[l];
    }
  }
  const double values = static_cast<double>(count) * a.length;
  const double mean = sum / values;
  const double variance = std::max(0.0, square / values - mean * mean);
  return {static_cast<float>(mean), static_cast<float>(1.0 / std::sqrt(variance + 1e-5))};
}

void toActivation(const torch::Tensor& x, LeanUNet::Activation& out) {
  const torch::Tensor input = x.to(torch::kFloat32).contiguous();
  const int batch = static_cast<int>(x.size(0));
  const int length = static_cast<int>(x.size(1));
  const int channels = static_cast<int>(x.size(2));
  const float* src = input.data_ptr<float>();
  out.resize(channels, batch, length);
  for (int s = 0; s < batch; ++s) {
    for (int l = 0; l < length; ++l) {
      for (int c = 0; c < channels; ++c) {
        out.row(c)[s * length + l] = src[(static_cast<size_t>(s) * length + l) * channels + c];
      }
    }
  }
}

torch::Tensor toTensor(const LeanUNet::Activation& a) {
  torch::Tensor out = torch::empty({a.batch, a.length, a.channels}, torch::kFloat32);
  float* dst = out.data_ptr<float>();
  for (int s = 0; s < a.batch; ++s) {
    for (int l = 0; l < a.length; ++l) {
      for (int c = 0; c < a.channels; ++c) {
        dst[(static_cast<size_t>(s) * a.length + l) * a.channels + c] = a.row(c)[s * a.length + l];
      }
    }
  }
  return out;
}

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

void applyDense(const LeanUNet::Dense& d, const float* x, int batch, float* y) {
  for (int b = 0; b < batch; ++b) {
    std::copy(d.bias.begin(), d.bias.end(), y + static_cast<ptrdiff_t>(b) * d.out);
  }
  product(d.weight, x, y, d.out, batch, d.in, 1, d.out);
}

void im2col(const LeanUNet::Conv& c, const LeanUNet::Activation& in, std::vector<float>& columns) {
  const int length = in.length;
  const int out_length = c.outputLength(length);
  const size_t channel_stride = static_cast<size_t>(in.batch) * length;
  if (c.transposed) {
    columns.assign(static_cast<size_t>(in.batch) * out_length * c.depth, 0.0f);
    forEachTap(c, in.batch, length, [&](int b, int o, int j, int at) {
      float* col = columns.data() + static_cast<size_t>(b * out_length + o) * c.depth;
      const float* src = in.data.data() + static_cast<ptrdiff_t>(b) * length + at;
      for (int i = 0; i < c.in; ++i) col[i * c.kernel + j] = src[i * channel_stride];
    });
    return;
  }
  // A forward convolution's taps at one output position are consecutive input positions, so
  // each channel's entries are one contiguous copy (the gather above wrote them one strided
  // value at a time: 15% of a replanning decision's time, perf). At a position whose taps run
  // past an end the in-range taps are still one run, after zeros: in locomotion's 8-state
  // windows half the positions are such edges, and every one at the 4- and 2-state depths.
  columns.resize(static_cast<size_t>(in.batch) * out_length * c.depth);
  const int taps = c.kernel;
  for (int b = 0; b < in.batch; ++b) {
    for (int o = 0; o < out_length; ++o) {
      float* col = columns.data() + static_cast<size_t>(b * out_length + o) * c.depth;
      const auto [first, lo, hi] = tapRun(c, length, o);
      const float* sample = in.data.data() + static_cast<ptrdiff_t>(b) * length;
      if (lo == 0 && hi == taps) {
        copyTaps(sample + first, channel_stride, c.in, taps, col);
        std::fill(col + static_cast<ptrdiff_t>(c.in) * taps, col + c.depth, 0.0f);
        continue;
      }
      std::fill(col, col + c.depth, 0.0f);
      for (int i = 0; i < c.in; ++i) {
        const float* channel = sample + i * channel_stride;
        for (int j = lo; j < hi; ++j) col[i * taps + j] = channel[first + j];
      }
    }
  }
}

void addColumnsBack(const LeanUNet::Conv& c, const std::vector<float>& columns,
                    LeanUNet::Activation& in) {
  const int length = in.length;
  const int out_length = c.outputLength(length);
  const size_t channel_stride = static_cast<size_t>(in.batch) * length;
  if (!c.transposed) {
    // The value gradient's convolutions are all forward: as in im2col, a position's in-range
    // taps are one run per channel. Each input value still gathers its terms in ascending
    // output position, so the sums are the same bits as the tap-by-tap scatter below.
    for (int b = 0; b < in.batch; ++b) {
      for (int o = 0; o < out_length; ++o) {
        const float* col = columns.data() + static_cast<size_t>(b * out_length + o) * c.depth;
        const auto [first, lo, hi] = tapRun(c, length, o);
        float* sample = in.data.data() + static_cast<ptrdiff_t>(b) * length;
        for (int i = 0; i < c.in; ++i) {
          float* channel = sample + i * channel_stride;
          const float* row = col + static_cast<ptrdiff_t>(i) * c.kernel;
          for (int j = lo; j < hi; ++j) channel[first + j] += row[j];
        }
      }
    }
    return;
  }
  forEachTap(c, in.batch, length, [&](int b, int o, int j, int at) {
    const float* col = columns.data() + static_cast<size_t>(b * out_length + o) * c.depth;
    float* dst = in.data.data() + static_cast<ptrdiff_t>(b) * length + at;
    for (int i = 0; i < c.in; ++i) dst[i * channel_stride] += col[i * c.kernel + j];
  });
}

}  // namespace hmd_planner::lean
