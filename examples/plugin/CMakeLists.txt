# A sample tracker plugin (`gaitbench run ... --plugin <this>.so --tracker depth_centroid`). A MODULE
# library: it links nothing of gaitbench, the registry's symbols come from the gaitbench executable
# that loads it (ENABLE_EXPORTS there).
add_library(gaitbench_sample_plugin MODULE sample_plugin.cc)
target_include_directories(gaitbench_sample_plugin PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitbench_sample_plugin PRIVATE Eigen3::Eigen)
gaitbench_set_warnings(gaitbench_sample_plugin)
