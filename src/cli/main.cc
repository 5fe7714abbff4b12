// cli: the orangesim entry point — wires the subcommands, turns every error into one line on
// stderr and a non-zero exit status.
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"orangesim: grasp-execution simulator and ORANGE grasp-synthesis toolkit"};
  app.name("orangesim");
  app.set_version_flag("--version", "orangesim 0.1.0");
  app.require_subcommand(1, 1);
  orangesim::cli::addMapsCommand(app);
  orangesim::cli::addEvalCommand(app);
  orangesim::cli::addDatasetCommand(app);
  orangesim::cli::addRunCommand(app);
  orangesim::cli::addSweepCommand(app);
  orangesim::cli::addSgtCommand(app);
  orangesim::cli::addHoldCommand(app);
  orangesim::cli::addRenderCommand(app);
  orangesim::cli::addTrainCommand(app);
  orangesim::cli::addPredictCommand(app);
  orangesim::cli::addAblationCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "orangesim: error: " << e.what() << " (see orangesim --help)\n";
    return 2;
  } catch (const orangesim::ExpectationFailed& e) {
    std::cerr << "orangesim: expectations not met: " << e.what() << "\n";
    return 1;
  } catch (const orangesim::Error& e) {
    // Bad input, or a refusal (a folder of another run): the same exit code as a bad flag.
    std::cerr << "orangesim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path given that cannot be made, read or written: bad input, said with the path and why.
    std::cerr << "orangesim: error: " << e.path1().string() << ": " << e.code().message() << " ("
              << e.what() << ")\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "orangesim: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
