// A shared library without gaitbench_register_trackers: --plugin must refuse it (exit 2).
extern "C" int gaitbench_not_a_plugin() { return 42; }
