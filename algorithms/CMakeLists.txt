# gaitbench_algorithms: the tracker API and registry, shared fits and filters, one folder per
# tracker. Depends on the core types of sim (images, cameras, poses, stamps) and nothing else.
add_library(gaitbench_algorithms tracker_registry.cc)
add_library(gaitbench::algorithms ALIAS gaitbench_algorithms)
target_sources(gaitbench_algorithms PRIVATE tracker_params.cc plugin_loader.cc
  reference/oracle.cc reference/perturbed_oracle.cc)
target_include_directories(gaitbench_algorithms PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitbench_algorithms PUBLIC gaitbench_sim_core)
target_link_libraries(gaitbench_algorithms PRIVATE ${CMAKE_DL_LIBS})
gaitbench_set_warnings(gaitbench_algorithms)
