# The regression gates: ctest -L regression. Not through gaitbench_add_test, for the label.
add_executable(regression_test regression_test.cc)
target_link_libraries(regression_test PRIVATE gaitbench_bench GTest::gtest GTest::gtest_main)
target_compile_definitions(regression_test PRIVATE GAITBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gaitbench_set_warnings(regression_test)
gtest_discover_tests(regression_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS regression ENVIRONMENT "LSAN_OPTIONS=print_suppressions=0")
