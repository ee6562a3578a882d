#include "bench/cli/compare_command.h"

#include <iostream>

#include "bench/metrics/compare.h"
#include "bench/metrics/results_json.h"

namespace gaitbench::bench {

CLI::App* add_compare_command(CLI::App& app, CompareArgs& args) {
  CLI::App* command = app.add_subcommand(
      "compare", "which figures moved between two results.json, and by how much");
  command->add_option("A", args.baseline, "baseline results.json")->required();
  command->add_option("B", args.current, "current results.json")->required();
  command
      ->add_option("--tolerance", args.tolerances,
                   "KIND=ABS[,REL] (kinds: joint_mm angle_deg share gait event_ms latency_ms "
                   "agreement) or FIGURE=ABS[,REL] for one figure path (repeatable)")
      ->type_name("KIND=ABS[,REL]");
  command->add_flag("--no-latency", args.no_latency, "leave latency figures out");
  return command;
}

int run_compare(const CompareArgs& args) {
  CompareTolerances tolerances;
  for (const std::string& spec : args.tolerances) apply_tolerance_spec(tolerances, spec);
  tolerances.latency = !args.no_latency;
  const CompareReport report = compare_results(read_results_json(args.baseline),
                                               read_results_json(args.current), tolerances);
  std::cout << report.full();
  return report.ok() ? 0 : 1;
}

}  // namespace gaitbench::bench
