// ctab: the command-line tool. Parses the command line and runs one subcommand.
#include <csignal>
#include <string>
#include <vector>

#include "cli/command.h"

int main(int argc, char** argv) {
  // A write past a file size limit (ulimit -f) fails with a one-line error naming the
  // file instead of killing the tool with SIGXFSZ mid-batch.
  std::signal(SIGXFSZ, SIG_IGN);
  using namespace ctab::cli;
  CLI::App app{"ctab: colour tables for robot-soccer vision (Colortable Studio)", "ctab"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ctab 0.1.0");
  const std::vector<Command> commands = {
      addInfoCommand(app),   addConvertCommand(app), addSegmentCommand(app), addBenchCommand(app),
      addRenderCommand(app), addEvalCommand(app),    addLearnCommand(app), addDiffCommand(app), addExperimentCommand(app),
      addCompensateCommand(app), addAutocalCommand(app),
      addCalibrateSimCommand(app), addRelightCommand(app)};
  // CLI11 says "A subcommand is required" of a mistyped one: name it and the choices.
  std::string names;
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || sub->get_name() == argv[1];
  }
  if (!known) return fail(std::string("unknown subcommand '") + argv[1] + "' (subcommands: " + names + ")");
  if (argc < 2) return fail("no subcommand given (subcommands: " + names + "; see ctab --help)");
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
