#pragma once
// Runs the real gaitbench binary (GAITBENCH_BINARY, defined for every test executable) with a
// command line, stdout and stderr captured through files in a test directory: what the CLI tests
// of every folder use.

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "../datasets/same_files.h"
#include "../datasets/test_dir.h"

namespace gaitbench::testing {

struct CliResult {
  int exit_code = -1;  // -1: killed by a signal
  std::string out;
  std::string err;
};

inline CliResult run(const TestDir& dir, const std::string& args) {
  const std::string command = std::string(GAITBENCH_BINARY) + " " + args + " >" +
                              (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

}  // namespace gaitbench::testing
