target_sources(gaitbench_sim PRIVATE depth_linearise.cc gl_projection.cc osmesa_renderer.cc)
