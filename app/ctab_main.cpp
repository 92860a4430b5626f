// ctab: the command-line tool. Parses the command line and runs one subcommand.
#include <vector>

#include "cli/command.h"

int main(int argc, char** argv) {
  using namespace ctab::cli;
  CLI::App app{"ctab: colour tables for robot-soccer vision (Colortable Studio)", "ctab"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ctab 0.1.0");
  const std::vector<Command> commands = {
      addInfoCommand(app),   addConvertCommand(app), addSegmentCommand(app), addBenchCommand(app),
      addRenderCommand(app), addEvalCommand(app),    addLearnCommand(app), addDiffCommand(app), addExperimentCommand(app),
      addCompensateCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    app.exit(e);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see ctab --help)");
  }
  for (const Command& command : commands)
    if (command.parser->parsed()) return command.run();
  return fail("no command given (see ctab --help)");
}
