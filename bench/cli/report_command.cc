#include "bench/cli/report_command.h"

#include <algorithm>
#include <iostream>

#include "bench/harness/report.h"
#include "bench/metrics/results_dir.h"
#include "sim/core/errors.h"

namespace gaitbench::bench {

namespace fs = std::filesystem;

std::vector<fs::path> results_dirs_in(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw sim::InputError(dir.string() + ": no such directory");
  if (fs::exists(dir / "results.json", ec)) return {dir};
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_directory(ec) && fs::exists(entry.path() / "results.json", ec)) {
      found.push_back(entry.path());
    }
  }
  if (found.empty()) {
    throw sim::InputError(dir.string() +
                          ": no results.json in it or in its subdirectories (a results "
                          "directory is what gaitbench run or score writes with --out)");
  }
  std::sort(found.begin(), found.end());
  return found;
}

CLI::App* add_report_command(CLI::App& app, ReportArgs& args) {
  CLI::App* command =
      app.add_subcommand("report", "one report.html across results directories (run, score)");
  command
      ->add_option("RESULTS_DIR", args.dirs,
                   "results directories, or folders of them (each subdirectory holding "
                   "results.json is one run)")
      ->required();
  command->add_option("--out", args.out, "the HTML file to write (default: ./report.html)");
  command->add_flag("--quiet", args.quiet, "print nothing on success");
  return command;
}

int run_report(const ReportArgs& args) {
  std::vector<ReportEntry> entries;
  for (const std::string& dir : args.dirs) {
    for (const fs::path& results : results_dirs_in(dir)) {
      ReportEntry entry;
      entry.run = read_results_dir(results, &entry.results);
      entries.push_back(std::move(entry));
    }
  }
  write_report(args.out, entries);
  if (!args.quiet) {
    std::cout << "report of " << entries.size() << (entries.size() == 1 ? " run" : " runs") << ": "
              << args.out << "\n";
  }
  return 0;
}

}  // namespace gaitbench::bench
