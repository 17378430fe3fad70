#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "hmd_planner/diffusion/lean_layers.h"
#include "hmd_planner/diffusion/lean_products.h"
#include "hmd_planner/diffusion/lean_unet.h"
#include "hmd_planner/diffusion/precision.h"
#include "hmd_planner/planning/trained_models.h"
#include "shipped_models.h"

using namespace hmd_planner;

namespace {

// Largest |lean - eager| over random inputs at every level, several batch sizes and lengths.
double maxDifference(TemporalUNet& net, const std::vector<int64_t>& lengths) {
  torch::NoGradGuard no_grad;
  LeanUNet lean(*net);
  const UNetConfig& c = net->config();
  double worst = 0.0;
  for (int64_t batch : {1, 3, 8}) {
    for (int64_t length : lengths) {
      const torch::Tensor x = torch::randn({batch, length, c.transition_dim});
      const torch::Tensor t = torch::randint(0, 256, {batch}, torch::kLong);
      const torch::Tensor level = c.num_levels > 0
                                      ? torch::randint(1, c.num_levels + 1, {batch}, torch::kLong)
                                      : torch::Tensor();
      const torch::Tensor eager = net->forward(x, t, level);
      const torch::Tensor fast = lean.forward(x, t, level);
      EXPECT_EQ(fast.sizes(), eager.sizes());
      worst = std::max(worst, (fast - eager).abs().max().item<double>());
    }
  }
  return worst;
}

}  // namespace

TEST(LeanUNet, MatchesTheEagerForwardForEveryShippedModel) {
  const auto dirs = shippedModelDirs("diffusion");
  ASSERT_GE(dirs.size(), 4u) << "expected the Large planner, two stitchers and the test fixture";
  for (const auto& dir : dirs) {
    // Seeded per model: its inputs do not depend on which other models the tree holds.
    torch::manual_seed(0);
    DiffusionModel model = loadDiffusionModel(dir.string());
    TemporalUNet& net = model.diffusion->model();
    std::vector<int64_t> horizons;
    for (const auto& level : model.levels) horizons.push_back(level.window.horizon);
    const double worst = maxDifference(net, horizons);
    EXPECT_LT(worst, 1e-4) << dir;
    // The shortest accepted length leaves one state at the bottom, where GroupNorm normalises a
    // group of 2-4 values: a near-zero variance amplifies the convolutions' float32 rounding up to
    // 1 / sqrt(eps) ~ 316 times in either forward (2.9e-4 measured on the tiny hopper fixture).
    const double shortest = maxDifference(net, {net->lengthMultiple()});
    EXPECT_LT(shortest, 1e-3) << dir;
    std::printf(
        "lean vs eager, %s: max |difference| %.2e at its horizons, %.2e at length %lld (%s "
        "weights)\n",
        dir.string().c_str(), worst, shortest, static_cast<long long>(net->lengthMultiple()),
        LeanUNet(*net).halfWeights() ? "float16" : "float32");
  }
}

TEST(LeanUNet, MatchesTheEagerForwardAtDiffusersWidthAndOddAcceptedLengths) {
  torch::manual_seed(1);
  // Diffuser's Maze2D network (3.68M parameters, three downsamplings' worth of channels) and a
  // two-level one with a 3-tap kernel, at lengths that are multiples of the downsampling only.
  TemporalUNet diffuser(UNetConfig{6, 32, {1, 4, 8}, 5, 0});
  diffuser->eval();
  EXPECT_LT(maxDifference(diffuser, {4, 12, 20, 36}), 1e-4);
  TemporalUNet small(UNetConfig{3, 16, {1, 2}, 3, 2});
  small->eval();
  EXPECT_LT(maxDifference(small, {2, 6, 10, 14}), 1e-4);
}

TEST(LeanUNet, ReadsFloat16ExactWeightsAsHalvesWithTheSameResults) {
  torch::manual_seed(2);
  TemporalUNet net(UNetConfig{6, 32, {1, 4, 8}, 5, 0});
  net->eval();
  // Random float32 weights are not float16 values: the kernels must keep reading float32.
  EXPECT_FALSE(LeanUNet(*net).halfWeights());
  torch::NoGradGuard no_grad;
  roundParametersToFloat16(*net);
  EXPECT_EQ(LeanUNet(*net).halfWeights(), LeanUNet::cpuReadsHalves())
      << "a packed model's weights are float16 values; kernels for " << LeanUNet::kernels();
  EXPECT_LT(maxDifference(net, {4, 16, 20}), 1e-4);
  // One weight that float16 cannot hold sends the whole network back to float32 weights.
  net->named_parameters()["downs.0.first.block1.conv.weight"].view(-1)[0] += 1e-6f;
  EXPECT_FALSE(LeanUNet(*net).halfWeights());
}

// On two threads the larger products split their rows between the cores; every output row is
// computed by the same kernel over the same depth either way, so the results are the same bits.
TEST(LeanUNet, SplittingProductsOverTwoThreadsGivesTheSameOutputs) {
  // Built without OpenMP the split would silently run on one thread and this test pass anyway.
  ASSERT_TRUE(lean::productsSplitOverThreads());
  torch::manual_seed(3);
  TemporalUNet net(UNetConfig{6, 32, {1, 4, 8}, 5, 0});
  net->eval();
  torch::NoGradGuard no_grad;
  roundParametersToFloat16(*net);
  const LeanUNet lean(*net);
  const int threads = torch::get_num_threads();
  for (int64_t batch : {1, 8}) {
    const torch::Tensor x = torch::randn({batch, 16, 6});
    const torch::Tensor t = torch::randint(0, 256, {batch}, torch::kLong);
    torch::set_num_threads(1);
    const torch::Tensor one = lean.forward(x, t, torch::Tensor());
    torch::set_num_threads(2);
    const torch::Tensor two = lean.forward(x, t, torch::Tensor());
    EXPECT_TRUE(torch::equal(one, two))
        << "batch " << batch << ": max |difference| " << (one - two).abs().max().item<double>();
  }
  torch::set_num_threads(threads);
}

TEST(LeanUNet, RefusesWhatTheEagerPathRefusesWithTheSameMessage) {
  TemporalUNet net(UNetConfig{4, 16, {1, 2, 4}, 5, 3});
  LeanUNet lean(*net);
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const torch::Tensor t = torch::zeros({2}, torch::kLong);
  const torch::Tensor level = torch::ones({2}, torch::kLong);
  const std::vector<std::pair<torch::Tensor, torch::Tensor>> bad{
      {torch::zeros({2, 10, 4}), level},                              // length not a multiple of 4
      {torch::zeros({2, 12, 5}), level},                              // wrong transition dim
      {torch::zeros({12, 4}), level},                                 // 2-d input
      {torch::zeros({2, 12, 4}), torch::Tensor()},                    // level missing
      {torch::zeros({2, 12, 4}), torch::full({2}, 4, torch::kLong)},  // level out of range
  };
  for (const auto& input : bad) {
    const torch::Tensor& x = input.first;
    const torch::Tensor& l = input.second;
    const std::string eager = message([&] { net->forward(x, t, l); });
    EXPECT_NE(eager, "no error");
    EXPECT_EQ(message([&] { lean.forward(x, t, l); }), eager);
  }
}

TEST(LeanLayers, MishPassesMatchLibTorchsMishAndItsGradient) {
  torch::manual_seed(3);
  torch::Tensor u = torch::randn({1000}) * 8.0;
  // Both clamps and the large-input branch, and a length off every vector width.
  u.index_put_({torch::indexing::Slice(0, 6)},
               torch::tensor({25.0, 20.0, 19.99, -87.0, -100.0, 0.0}));
  std::vector<float> values(u.data_ptr<float>(), u.data_ptr<float>() + u.numel());
  const int n = static_cast<int>(values.size()) - 3;

  std::vector<float> activated = values;
  lean::affineMish(activated.data(), n, 1.0F, 0.0F);
  torch::Tensor input = u.clone().requires_grad_(true);
  const torch::Tensor reference = torch::mish(input);
  reference.sum().backward();
  std::vector<float> derivative(values.size(), -1.0F);
  lean::mishDerivatives(values.data(), derivative.data(), n);
  for (int i = 0; i < n; ++i) {
    const float want = reference[i].item<float>();
    EXPECT_NEAR(activated[i], want, 1e-6 * std::max(1.0F, std::abs(want))) << "u = " << values[i];
    EXPECT_NEAR(derivative[i], input.grad()[i].item<float>(), 1e-5) << "u = " << values[i];
  }
  EXPECT_EQ(activated[n], values[n]) << "past n nothing is written";
  EXPECT_EQ(derivative[n], -1.0F);

  // Per-value scale and shift give affineMish's value with that scale and shift, bit for bit.
  std::vector<float> scale(values.size());
  std::vector<float> shift(values.size());
  std::vector<float> each = values;
  for (size_t i = 0; i < values.size(); ++i) {
    scale[i] = 0.5F + 0.01F * static_cast<float>(i % 7);
    shift[i] = -0.3F + 0.1F * static_cast<float>(i % 5);
  }
  lean::affineMishEach(each.data(), n, scale.data(), shift.data());
  for (int i = 0; i < n; ++i) {
    float one = values[i];
    lean::affineMish(&one, 1, scale[i], shift[i]);
    EXPECT_EQ(each[i], one) << "value " << i;
  }
}

// The passes give each value the same bits wherever their buffers lie. A vectorised loop checks
// at run time whether its arrays lie closer than one vector and then takes its scalar loop, so
// the scalar and vector code must compute alike (the value head's last Mish runs over 8 values,
// 2 windows x 4 units, whose output was allocated just after its input).
TEST(LeanLayers, MishPassesGiveTheSameBitsWhereverTheirBuffersLie) {
  torch::manual_seed(5);
  const torch::Tensor u = torch::randn({4000}) * 4.0;
  const float* pool = u.data_ptr<float>();
  int compared = 0;
  for (const int n : {5, 8, 13, 40}) {
    for (int first = 0; first + n <= 4000; first += 25 * n) {
      // Each pass's output (or, for the per-value affine, its scale and shift) `gap` values past
      // the input's end; the reference's lie far past it.
      const auto passesAt = [&](int gap) {
        std::vector<float> buffer(static_cast<size_t>(3 * n + 64));
        float* in = buffer.data();
        float* out = in + n + gap;
        std::copy_n(pool + first, n, in);
        std::vector<float> results;
        lean::mishDerivatives(in, out, n);
        results.insert(results.end(), out, out + n);
        const std::vector<float> upstream(static_cast<size_t>(n), 0.7F);
        lean::mishGradient(in, upstream.data(), out, n);
        results.insert(results.end(), out, out + n);
        std::fill_n(out, n, 0.9F);  // the scale, then the shift after it
        std::fill_n(out + n, n, 0.1F);
        lean::affineMishEach(in, n, out, out + n);
        results.insert(results.end(), in, in + n);
        return results;
      };
      const std::vector<float> reference = passesAt(64);
      for (int gap = 0; gap < 20; ++gap) {
        EXPECT_EQ(passesAt(gap), reference) << n << " values from " << first << ", gap " << gap;
        ++compared;
      }
      std::vector<float> in_place(pool + first, pool + first + n);
      std::vector<float> shifted(static_cast<size_t>(n) + 7);
      std::copy_n(pool + first, n, shifted.begin() + 7);
      lean::affineMish(in_place.data(), n, 0.9F, 0.1F);
      lean::affineMish(shifted.data() + 7, n, 0.9F, 0.1F);
      EXPECT_EQ(std::vector<float>(shifted.begin() + 7, shifted.end()), in_place) << first;
    }
  }
  EXPECT_GT(compared, 1000);
}

namespace {

// A forward convolution with `in` channels, its depth padded as LeanUNet pads it.
LeanUNet::Conv forwardConv(int in, int kernel, int stride, int padding) {
  LeanUNet::Conv c;
  c.in = in;
  c.out = 2;
  c.kernel = kernel;
  c.stride = stride;
  c.padding = padding;
  c.depth =
      (in * kernel + lean::kDepthAlignment - 1) / lean::kDepthAlignment * lean::kDepthAlignment;
  return c;
}

// (kernel, stride, padding, length): a block's convolution (kernel 5, padding 2) and the down
// path's (kernel 3, stride 2, padding 1) over 6 positions, where interior positions copy whole
// runs, and over 2, shorter than the kernel, where every position's taps run past both ends.
const std::vector<std::tuple<int, int, int, int>> kConvShapes{
    {5, 1, 2, 6}, {3, 2, 1, 6}, {1, 1, 0, 6}, {5, 1, 2, 2}, {3, 2, 1, 2}};

}  // namespace

TEST(LeanLayers, Im2colHoldsEveryTapWithZerosOutsideTheSequenceAndPastTheDepth) {
  for (const auto& [kernel, stride, padding, length] : kConvShapes) {
    const LeanUNet::Conv c = forwardConv(3, kernel, stride, padding);
    LeanUNet::Activation in;
    in.resize(c.in, 2, length);
    for (size_t i = 0; i < in.data.size(); ++i) in.data[i] = 1.0F + static_cast<float>(i);
    std::vector<float> columns(7, 123.0F);  // stale contents must not survive
    lean::im2col(c, in, columns);
    const int out_length = c.outputLength(in.length);
    ASSERT_EQ(columns.size(), static_cast<size_t>(2 * out_length * c.depth));
    for (int b = 0; b < 2; ++b) {
      for (int o = 0; o < out_length; ++o) {
        const float* col = columns.data() + static_cast<size_t>(b * out_length + o) * c.depth;
        for (int i = 0; i < c.in; ++i) {
          for (int j = 0; j < kernel; ++j) {
            const int at = o * stride + j - padding;
            const float want = at >= 0 && at < in.length ? in.sample(i, b)[at] : 0.0F;
            EXPECT_EQ(col[i * kernel + j], want)
                << "kernel " << kernel << " sample " << b << " position " << o << " channel " << i
                << " tap " << j;
          }
        }
        for (int k = c.in * kernel; k < c.depth; ++k) EXPECT_EQ(col[k], 0.0F);
      }
    }
  }
}

TEST(LeanLayers, AddColumnsBackSumsEveryTapIntoItsInputInOutputOrder) {
  // The value gradient's step back through a convolution: each input value gathers the column
  // entries of every tap that read it, in ascending output position (so bit for bit).
  for (const auto& [kernel, stride, padding, length] : kConvShapes) {
    const LeanUNet::Conv c = forwardConv(3, kernel, stride, padding);
    const int out_length = c.outputLength(length);
    std::vector<float> columns(static_cast<size_t>(2 * out_length * c.depth));
    for (size_t k = 0; k < columns.size(); ++k) {
      columns[k] = 0.1F * static_cast<float>(k % 13) - 0.45F;
    }
    LeanUNet::Activation in;
    in.resize(c.in, 2, length);
    for (size_t k = 0; k < in.data.size(); ++k) in.data[k] = 0.01F * static_cast<float>(k);
    const std::vector<float> before = in.data;
    lean::addColumnsBack(c, columns, in);
    for (int b = 0; b < 2; ++b) {
      for (int i = 0; i < c.in; ++i) {
        for (int at = 0; at < length; ++at) {
          float want = before[(static_cast<size_t>(i) * 2 + b) * length + at];
          for (int o = 0; o < out_length; ++o) {
            const int j = at + padding - o * stride;
            if (j < 0 || j >= kernel) continue;
            want += columns[static_cast<size_t>(b * out_length + o) * c.depth +
                            static_cast<size_t>(i) * kernel + j];
          }
          EXPECT_EQ(in.sample(i, b)[at], want)
              << "kernel " << kernel << " length " << length << " sample " << b << " channel " << i
              << " position " << at;
        }
      }
    }
  }
}
