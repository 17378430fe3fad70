// Linear vs Exponential curves of finished PTE runs:
// `hmd_pte_plot --runs linear=DIR,exponential=DIR --title maze2d-xxlarge --paper xxlarge --out
// F.png`.
#include <iostream>

#include "hmd_pte/pte_plots.h"
#include "hmd_pte/pte_run.h"
#include "hmd_sim/cli_args.h"

int main(int argc, char** argv) {
  using namespace hmd_pte;
  try {
    const hmd_sim::CliArgs args(argc, argv, {"runs", "title", "paper", "out"});
    std::vector<std::pair<std::string, std::vector<RoundStats>>> runs;
    for (const std::string& item : args.requiredList("runs")) {
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
        throw std::invalid_argument("--runs: expected LABEL=DIR[,LABEL=DIR...], got '" + item +
                                    "'");
      }
      runs.emplace_back(item.substr(0, eq), loadRunStats(item.substr(eq + 1)));
    }
    std::vector<PaperPoint> paper;
    const std::string reference = args.text("paper", "");
    if (reference == "xxlarge") {
      // The paper's XXLarge curves: Linear ~700 steps and >65% coverage by round 5,
      // Exponential >1,500 steps and >80%.
      paper = {{"paper Linear (r5)", 5, 700.0, 0.65}, {"paper Exponential (r5)", 5, 1500.0, 0.80}};
    } else if (!reference.empty()) {
      throw std::invalid_argument(
          "--paper: expected xxlarge (the paper reports PTE curves for "
          "XXLarge only), got '" +
          reference + "'");
    }
    const std::string out = args.requiredText("out");
    plotPteCurves(runs, paper, args.text("title", "PTE"), out);
    for (const auto& [label, rounds] : runs) {
      std::cout << label << ":\n";
      for (const auto& r : rounds) std::cout << "  " << formatRoundStats(r) << "\n";
    }
    std::cout << "wrote " << out << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hmd_pte_plot: " << e.what() << "\n";
    return 1;
  }
}
