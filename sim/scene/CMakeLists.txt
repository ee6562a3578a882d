target_sources(gaitbench_sim PRIVATE scene.cc scene_loader.cc scene_writer.cc simulator.cc)
target_sources(gaitbench_sim PRIVATE motion_factory.cc)
