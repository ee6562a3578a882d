#pragma once
// `gaitbench compare A.json B.json [--tolerance KIND=ABS[,REL]]... [--no-latency]`: which figures
// moved from A (baseline) to B and by how much (bench/metrics/compare.h). Exit 0 when nothing got
// worse beyond tolerance, 1 when something did, 2 for bad input.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace gaitbench::bench {

struct CompareArgs {
  std::string baseline;
  std::string current;
  std::vector<std::string> tolerances;
  bool no_latency = false;
};

CLI::App* add_compare_command(CLI::App& app, CompareArgs& args);
int run_compare(const CompareArgs& args);

}  // namespace gaitbench::bench
