// cli: `orangesim ablation PLAN.yaml` — trains and scores the paper's ablation variants on one
// dataset (orange/ablation.h) and prints the table next to the paper's numbers.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "orange/ablation.h"

namespace orangesim::cli {

void addAblationCommand(CLI::App& app) {
  struct Args {
    std::string plan;
    bool no_progress = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "ablation", "Train and score a list of model variants (experiments/ablation.yaml)");
  sub->add_option("plan", args->plan, "ablation plan (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_flag("--no-progress", args->no_progress, "no progress bars");
  sub->callback([args] {
    const orange::AblationPlan plan = orange::loadAblationPlan(args->plan);
    const auto rows = orange::runAblation(plan, !args->no_progress);
    std::cout << orange::ablationTable(plan, rows) << "written to " << plan.out << "/table.md\n";
  });
}

}  // namespace orangesim::cli
