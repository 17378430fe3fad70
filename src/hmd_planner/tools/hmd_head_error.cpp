// Held-out error of a trained head: `hmd_head_error --model DIR --data BAG[,BAG...]
// [--max-transitions N] [--out FILE.json]`. DIR is a model directory of kind reward
// (r(s_t, a_t) against the recorded reward) or inverse_dynamics (IDM(s_t, s_t+1) against the
// recorded action, within each trajectory). Prints the transitions scored, and per output the
// mean absolute error, the root mean squared error and R^2 = 1 - SSE / SST, in the data's
// units, beside the targets' mean and spread. Give data the head was not trained on (another
// collection seed of the same policy) for a held-out figure.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "hmd_planner/planning/model_files.h"
#include "hmd_planner/planning/trained_models.h"
#include "hmd_planner/training/trajectory_dataset.h"
#include "hmd_sim/cli_args.h"

int main(int argc, char** argv) {
  using namespace hmd_planner;
  try {
    const hmd_sim::CliArgs args(argc, argv, {"model", "data", "max-transitions", "out"});
    const std::string dir = args.requiredText("model");
    const std::string file = dir + "/config.yaml";
    const std::string kind = requireField<std::string>(loadYamlFile(file), "kind", file);
    if (kind != "reward" && kind != "inverse_dynamics") {
      throw std::invalid_argument("--model: " + file + " has kind '" + kind +
                                  "', expected reward or inverse_dynamics");
    }
    const bool reward = kind == "reward";
    const HeadModel head = loadHeadModel(dir, kind);
    const int64_t limit = args.integer("max-transitions", 200000, 1, 100000000);
    const auto records = TrajectoryDataset::readBags(args.requiredList("data"));
    const int obs_dim = head.header.obs_dim;
    const int da = head.header.action_dim;
    // Reward: every step scores (s_t, a_t) -> r_t; inverse dynamics: (s_t, s_t+1) -> a_t needs
    // the next state of the same trajectory.
    int64_t n = 0;
    for (const auto& r : records) {
      if (r.obs_dim != obs_dim || r.action_dim != da) {
        throw std::invalid_argument("--data: trajectory " + std::to_string(r.id) + " has " +
                                    std::to_string(r.obs_dim) + "-dim observations and " +
                                    std::to_string(r.action_dim) + "-dim actions, the head " +
                                    std::to_string(obs_dim) + " and " + std::to_string(da));
      }
      n += reward ? r.length() : std::max(0, r.length() - 1);
    }
    n = std::min(n, limit);
    if (n == 0) throw std::invalid_argument("--data: no transitions to score");
    Eigen::MatrixXd from(n, obs_dim);
    Eigen::MatrixXd other(n, reward ? da : obs_dim);  // actions (reward) or next states
    Eigen::MatrixXd truth(n, reward ? 1 : da);
    int64_t i = 0;
    for (const auto& r : records) {
      const int usable = reward ? r.length() : r.length() - 1;
      for (int t = 0; t < usable && i < n; ++t, ++i) {
        const auto obs = [&](int k) {
          return Eigen::Map<const Eigen::VectorXf>(r.observationAt(k), obs_dim).cast<double>();
        };
        const Eigen::VectorXd action =
            Eigen::Map<const Eigen::VectorXf>(r.actions.data() + static_cast<size_t>(t) * da, da)
                .cast<double>();
        from.row(i) = obs(t).transpose();
        if (reward) {
          other.row(i) = action.transpose();
          truth(i, 0) = r.rewards[static_cast<size_t>(t)];
        } else {
          other.row(i) = obs(t + 1).transpose();
          truth.row(i) = action.transpose();
        }
      }
    }
    const Eigen::MatrixXd predicted =
        reward ? Eigen::MatrixXd(inferRewards(head, from, other)) : inferActions(head, from, other);
    std::ostringstream json;
    json << "{\n  \"model\": \"" << dir << "\",\n  \"kind\": \"" << kind
         << "\",\n  \"transitions\": " << n << ",\n  \"outputs\": [";
    std::printf("%s %s: %ld transitions\n", kind.c_str(), dir.c_str(), static_cast<long>(n));
    std::printf("| output | target mean | target std | MAE | RMSE | R^2 |\n");
    for (Eigen::Index c = 0; c < truth.cols(); ++c) {
      const Eigen::ArrayXd error = (predicted.col(c) - truth.col(c)).array();
      const double mean = truth.col(c).mean();
      const double sst = (truth.col(c).array() - mean).square().sum();
      const double sse = error.square().sum();
      const double mae = error.abs().mean();
      const double rmse = std::sqrt(sse / static_cast<double>(n));
      const double std_dev = std::sqrt(sst / static_cast<double>(n));
      const double r2 = sst > 0 ? 1.0 - sse / sst : 0.0;
      std::printf("| %ld | %.4f | %.4f | %.4f | %.4f | %.4f |\n", static_cast<long>(c), mean,
                  std_dev, mae, rmse, r2);
      json << (c ? ", " : "") << "{\"mean\": " << mean << ", \"std\": " << std_dev
           << ", \"mae\": " << mae << ", \"rmse\": " << rmse << ", \"r2\": " << r2 << "}";
    }
    json << "]\n}\n";
    if (args.has("out")) {
      const std::string path = args.text("out", "");
      writeTextAtomically(path, json.str());
      std::printf("wrote %s\n", path.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_head_error: " << e.what() << "\n";
    return 1;
  }
}
