# gaitbench_datasets: the on-disk dataset format, its writer, reader and exporters, and generation.
add_library(gaitbench_datasets
  checksums.cc csv_file.cc dataset_info.cc dataset_writer.cc file_util.cc frame_pipeline.cc
  generate.cc png_io.cc progress.cc resume.cc sweep.cc sweep_generate.cc sweep_info.cc)
add_library(gaitbench::datasets ALIAS gaitbench_datasets)
target_link_libraries(gaitbench_datasets
  PUBLIC gaitbench_sim
  PRIVATE PNG::PNG ZLIB::ZLIB yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
gaitbench_set_warnings(gaitbench_datasets)
