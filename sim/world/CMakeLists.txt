target_sources(gaitbench_sim PRIVATE obj_mesh.cc rollator.cc world.cc)
target_sources(gaitbench_sim PRIVATE physics_world.cc rollator_wheels.cc)
target_sources(gaitbench_sim PRIVATE furniture.cc)
