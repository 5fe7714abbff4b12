// cli: the subcommands of the orangesim program; each adds itself to the app and runs from the
// CLI11 callback. Errors are thrown as orangesim::Error and reported by main.
#pragma once

#include <CLI/CLI.hpp>

namespace orangesim::cli {

void addMapsCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addDatasetCommand(CLI::App& app);
// `dataset confirm`, added by addDatasetCommand (confirm_command.cc).
void addConfirmCommand(CLI::App* dataset);
void addHoldCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addTrainCommand(CLI::App& app);
void addPredictCommand(CLI::App& app);
void addAblationCommand(CLI::App& app);
void addSgtCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);

}  // namespace orangesim::cli
