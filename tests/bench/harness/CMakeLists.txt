gaitbench_add_test(bench_report_test
  SOURCES svg_plot_test.cc report_test.cc report_cli_test.cc report_fixture.cc
  LIBS gaitbench_bench)
add_dependencies(bench_report_test gaitbench)
