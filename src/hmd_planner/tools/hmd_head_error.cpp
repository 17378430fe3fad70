// Held-out error of a trained head: `hmd_head_error --model DIR --data BAG[,BAG...]
// [--max-transitions N] [--out FILE.json]`. DIR is a model directory of kind reward
// (r(s_t, a_t) against the recorded reward) or inverse_dynamics (IDM(s_t, s_t+1) against the
// recorded action, within each trajectory). Prints the transitions scored, and per output the
// mean absolute error, the root mean squared error and R^2 = 1 - SSE / SST, in the data's
// units, beside the targets' mean and spread. Give data the head was not trained on (another
// collection seed of the same policy) for a held-out figure.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "hmd_planner/planning/trained_models.h"
#include "hmd_planner/training/trajectory_dataset.h"
#include "hmd_sim/cli_args.h"

namespace {

std::vector<std::string> splitPaths(const std::string& list) {
  std::vector<std::string> paths;
  std::stringstream in(list);
  std::string path;
  while (std::getline(in, path, ',')) {
    if (!path.empty()) paths.push_back(path);
  }
  return paths;
}

std::string kindOf(const std::string& dir) {
  std::ifstream config(dir + "/config.yaml");
  std::string line;
  while (std::getline(config, line)) {
    if (line.rfind("kind:", 0) == 0) {
      std::string kind = line.substr(5);
      kind.erase(0, kind.find_first_not_of(' '));
      return kind;
    }
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hmd_planner;
  try {
    const hmd_sim::CliArgs args(argc, argv, {"model", "data", "max-transitions", "out"});
    const std::string dir = args.requiredText("model");
    const std::string kind = kindOf(dir);
    if (kind != "reward" && kind != "inverse_dynamics") {
      throw std::invalid_argument("--model: " + dir + "/config.yaml has kind '" + kind +
                                  "', expected reward or inverse_dynamics");
    }
    const HeadModel head = loadHeadModel(dir, kind);
    const int64_t limit = args.integer("max-transitions", 200000, 1, 100000000);
    const auto records = TrajectoryDataset::readBags(splitPaths(args.requiredText("data")));
    const int obs_dim = head.header.obs_dim;
    const int da = head.header.action_dim;
    std::vector<Eigen::VectorXd> states;
    std::vector<Eigen::VectorXd> second;  // next states (IDM) or actions (reward)
    std::vector<Eigen::VectorXd> targets;
    for (const auto& r : records) {
      if (r.obs_dim != obs_dim || r.action_dim != da) {
        throw std::invalid_argument("--data: trajectory " + std::to_string(r.id) + " has " +
                                    std::to_string(r.obs_dim) + "-dim observations and " +
                                    std::to_string(r.action_dim) + "-dim actions, the head " +
                                    std::to_string(obs_dim) + " and " + std::to_string(da));
      }
      const int usable = kind == "reward" ? r.length() : r.length() - 1;
      for (int t = 0; t < usable && static_cast<int64_t>(states.size()) < limit; ++t) {
        const Eigen::VectorXd s =
            Eigen::Map<const Eigen::VectorXf>(r.observationAt(t), obs_dim).cast<double>();
        const Eigen::VectorXd a =
            Eigen::Map<const Eigen::VectorXf>(r.actions.data() + static_cast<size_t>(t) * da, da)
                .cast<double>();
        states.push_back(s);
        if (kind == "reward") {
          second.push_back(a);
          targets.push_back(Eigen::VectorXd::Constant(1, r.rewards[static_cast<size_t>(t)]));
        } else {
          second.push_back(
              Eigen::Map<const Eigen::VectorXf>(r.observationAt(t + 1), obs_dim).cast<double>());
          targets.push_back(a);
        }
      }
    }
    if (states.empty()) throw std::invalid_argument("--data: no transitions to score");
    const auto n = static_cast<Eigen::Index>(states.size());
    Eigen::MatrixXd from(n, obs_dim);
    Eigen::MatrixXd other(n, second.front().size());
    Eigen::MatrixXd truth(n, targets.front().size());
    for (Eigen::Index i = 0; i < n; ++i) {
      from.row(i) = states[static_cast<size_t>(i)].transpose();
      other.row(i) = second[static_cast<size_t>(i)].transpose();
      truth.row(i) = targets[static_cast<size_t>(i)].transpose();
    }
    Eigen::MatrixXd predicted;
    if (kind == "reward") {
      predicted = inferRewards(head, from, other);
    } else {
      predicted = inferActions(head, from, other);
    }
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
      const std::string tmp = path + ".tmp";
      std::ofstream(tmp) << json.str();
      if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        throw std::runtime_error(path + ": could not write the results");
      }
      std::printf("wrote %s\n", path.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_head_error: " << e.what() << "\n";
    return 1;
  }
}
