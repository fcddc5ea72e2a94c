// `verge experiment FILE.yaml`: a scheduler-policy experiment (issue 7) on the
// virtual clock, with the same allocation code as the scheduler process.
// Prints a table per policy, writes summary.csv / frames.csv and plots.
#include <filesystem>
#include <iostream>

#include "cli.h"
#include "common/error.h"
#include "scheduler/experiment.h"

namespace {
verge::cli::Registrar reg("experiment", [](CLI::App& app) {
  auto* cmd = app.add_subcommand("experiment", "Compare scheduler policies on an experiment file (deploy/experiments/)");
  auto file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  auto frames = std::make_shared<int>(0);
  auto seeds = std::make_shared<int>(0);
  auto no_plots = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "experiment YAML file")->required();
  cmd->add_option("--out", *out_dir, "folder for summary.csv, frames.csv and plots (default out/experiments/<name>)");
  cmd->add_option("--frames", *frames, "override the number of frames");
  cmd->add_option("--seeds", *seeds, "override the seeds with 1..N");
  cmd->add_flag("--no-plots", *no_plots, "write the CSV files but no plots");
  cmd->callback([=] {
    verge::sched::ExperimentSpec spec = verge::sched::ExperimentSpec::Load(*file);
    if (*frames < 0) throw verge::InputError("--frames", "must be positive");
    if (*frames > 0) spec.frames = *frames;
    if (*seeds < 0) throw verge::InputError("--seeds", "must be positive");
    if (*seeds > 0) {
      spec.seeds.clear();
      for (int i = 1; i <= *seeds; ++i) spec.seeds.push_back(uint64_t(i));
    }
    const verge::sched::ExperimentResult result = verge::sched::RunExperiment(spec);
    std::cout << verge::sched::FormatExperimentTable(spec, result);
    const std::string dir = out_dir->empty() ? "out/experiments/" + spec.name : *out_dir;
    verge::sched::WriteExperimentCsv(result, dir);
    std::cout << "wrote " << dir << "/summary.csv, " << dir << "/frames.csv\n";
    if (!*no_plots) {
      verge::cli::RunPlotScript("experiment_plots.py", {dir, spec.name});
      std::cout << "wrote " << dir << "/utility.png, " << dir << "/running.png\n";
    }
  });
});
}  // namespace
