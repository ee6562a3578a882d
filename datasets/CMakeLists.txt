# gaitbench_datasets: the on-disk dataset format, its writer, reader and exporters, and generation.
add_library(gaitbench_datasets
  csv_file.cc dataset_info.cc dataset_writer.cc file_util.cc frame_pipeline.cc generate.cc png_encoder.cc
  png_io.cc rgb_writer.cc)
add_library(gaitbench::datasets ALIAS gaitbench_datasets)
target_link_libraries(gaitbench_datasets
  PUBLIC gaitbench_sim
  PRIVATE PNG::PNG PkgConfig::LIBDEFLATE nlohmann_json::nlohmann_json Threads::Threads)
gaitbench_set_warnings(gaitbench_datasets)
