// Copies a trained model directory for committing:
//   hmd_pack_model --in DIR --out DIR [--dtype fp16|fp32]
// The network's parameters are written in the given dtype (fp16 halves the bytes git keeps;
// buffers stay float32), config.yaml gains `weights_dtype` and `parameters`, and train_log.csv and
// plan_validity.csv come along; checkpoint/ (optimiser state) stays behind. The loaders read
// either dtype into float32 networks. Writes into a temporary directory and renames it, so a
// killed run leaves the old OUT or the new one.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/trained_models.h"
#include "hmd_sim/cli_args.h"

namespace fs = std::filesystem;

namespace {

// The network of any model kind, its weights loaded (the loaders check them against config.yaml).
std::shared_ptr<torch::nn::Module> loadNetwork(const std::string& dir, const std::string& kind) {
  if (kind == "diffusion") {
    auto model = hmd_planner::loadDiffusionModel(dir, hmd_planner::InferencePath::kEager);
    return model.diffusion->model().ptr();
  }
  if (kind == "value") return hmd_planner::loadValueModel(dir).value.ptr();
  return hmd_planner::loadHeadModel(dir, kind).mlp.ptr();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hmd_planner;
  try {
    const hmd_sim::CliArgs args(argc, argv, {"in", "out", "dtype"}, {});
    const std::string in = args.requiredText("in");
    const std::string out = args.requiredText("out");
    const std::string dtype_name = args.text("dtype", "fp16");
    if (dtype_name != "fp16" && dtype_name != "fp32") {
      throw std::invalid_argument("--dtype is '" + dtype_name + "': expected fp16 or fp32");
    }
    if (fs::weakly_canonical(in) == fs::weakly_canonical(out)) {
      throw std::invalid_argument("--out is --in: expected another directory");
    }
    const std::string config_file = in + "/config.yaml";
    YAML::Node config = loadYamlFile(config_file);
    const auto kind = requireField<std::string>(config, "kind", config_file);
    const auto network = loadNetwork(in, kind);
    const auto dtype = dtype_name == "fp16" ? torch::kFloat16 : torch::kFloat32;
    {
      torch::NoGradGuard no_grad;
      for (auto& parameter : network->parameters()) parameter.set_data(parameter.to(dtype));
    }
    const fs::path tmp = out + ".tmp";
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    saveWeights(*network, (tmp / "weights.pt").string());
    config["weights"] = "weights.pt";
    config["weights_dtype"] = dtype_name;
    int64_t parameters = 0;
    for (const auto& parameter : network->parameters()) parameters += parameter.numel();
    config["parameters"] = parameters;
    YAML::Emitter emitter;
    emitter << config;
    {
      std::ofstream yaml(tmp / "config.yaml");
      yaml << emitter.c_str() << "\n";
      if (!yaml) throw ModelError((tmp / "config.yaml").string() + ": could not write");
    }
    for (const char* log : {"train_log.csv", "plan_validity.csv"}) {
      if (fs::exists(fs::path(in) / log)) fs::copy_file(fs::path(in) / log, tmp / log);
    }
    const fs::path old = out + ".old";
    fs::remove_all(old);
    if (fs::exists(out)) fs::rename(out, old);
    fs::rename(tmp, out);
    fs::remove_all(old);
    std::cout << "wrote " << out << " (" << kind << ", " << dtype_name << " weights, "
              << fs::file_size(fs::path(out) / "weights.pt") << " bytes)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_pack_model: " << e.what() << "\n";
    return 1;
  }
}
