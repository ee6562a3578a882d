# The exporters, each output opened by the tool or library that reads the format: fakenect and a
# libfreenect program, PCL, libarchive (and tar), a BVH parse, OpenSim's column layout.
add_executable(fakenect_replay fakenect_replay.c)
target_include_directories(fakenect_replay PRIVATE ${GAITBENCH_FREENECT_INCLUDE})
target_link_libraries(fakenect_replay PRIVATE ${GAITBENCH_FREENECT_SYNC})

gaitbench_add_test(datasets_export_test
  SOURCES export_test.cc lzf_test.cc
  LIBS gaitbench_datasets nlohmann_json::nlohmann_json LibArchive::LibArchive pcl_common pcl_io)
add_dependencies(datasets_export_test fakenect_replay)
target_compile_definitions(datasets_export_test PRIVATE
  GAITBENCH_FAKENECT="${GAITBENCH_FAKENECT}"
  GAITBENCH_FAKENECT_REPLAY="$<TARGET_FILE:fakenect_replay>")
