#include "bench/cli/export_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "datasets/export/export.h"
#include "sim/core/errors.h"

namespace gaitbench::bench {

CLI::App* add_export_command(CLI::App& app, ExportArgs& args) {
  CLI::App* command = app.add_subcommand("export", "write a dataset in a format other tools read");
  command->add_option("DIR", args.dir, "dataset directory (complete)")->required();
  command->add_option("--to", args.to, "fakenect | pcd | bvh | trc | webdataset")->required();
  command->add_option("--out", args.out, "output directory (must not exist or be empty)")
      ->required();
  command->add_option("--sensor", args.sensor, "export only this sensor");
  command
      ->add_option("--shard-size", args.shard_bytes,
                   "webdataset: shard size limit, bytes (suffixes kB, MB, GB); default 1 GB")
      ->transform(CLI::AsSizeValue(true));
  command->add_flag("--quiet", args.quiet, "no progress and no summary");
  return command;
}

int run_export(const ExportArgs& args) {
  const auto format = datasets::export_format_from_name(args.to);
  if (!format) {
    throw sim::InputError("--to " + args.to +
                          ": unknown format (fakenect | pcd | bvh | trc | webdataset)");
  }
  datasets::ExportOptions options;
  if (!args.sensor.empty()) options.sensor = args.sensor;
  options.shard_bytes = args.shard_bytes;
  options.progress = !args.quiet && isatty(fileno(stderr)) != 0;
  const datasets::ExportSummary summary =
      datasets::export_dataset(args.dir, *format, args.out, options);
  if (!args.quiet) std::cout << summary.brief() << "\n";
  return 0;
}

}  // namespace gaitbench::bench
