// Runs the ctab binary as a script would: arguments, exit code, stdout and stderr.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "test_support.h"

namespace ctab::test {

struct CliRun {
  int exitCode = -1;
  std::string out, err;
};

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs a program with arguments (and optional VAR=value settings before it), its
/// standard input read from a file.
inline CliRun runProgram(const std::string& program, const ScratchDir& dir,
                         const std::vector<std::string>& args, const std::string& env = {},
                         const std::string& stdinPath = "/dev/null") {
  std::string cmd = (env.empty() ? "" : env + " ") + shellQuote(program);
  for (const auto& a : args)
    cmd += " " + shellQuote(a);
  cmd += " >" + shellQuote(dir.file("stdout.txt")) + " 2>" + shellQuote(dir.file("stderr.txt")) +
         " <" + shellQuote(stdinPath);
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readText(dir.file("stdout.txt"));
  r.err = readText(dir.file("stderr.txt"));
  std::filesystem::remove(dir.file("stdout.txt"));
  std::filesystem::remove(dir.file("stderr.txt"));
  return r;
}

#ifdef CTAB_BINARY
inline CliRun runCtab(const ScratchDir& dir, const std::vector<std::string>& args) {
  return runProgram(CTAB_BINARY, dir, args);
}
/// Runs ctab with `input` on its standard input.
inline CliRun runCtabWithInput(const ScratchDir& dir, const std::vector<std::string>& args,
                               const std::string& input) {
  const std::string path = dir.file("stdin.txt");
  std::ofstream(path, std::ios::binary) << input;
  CliRun r = runProgram(CTAB_BINARY, dir, args, {}, path);
  std::filesystem::remove(path);
  return r;
}
#endif

}  // namespace ctab::test
