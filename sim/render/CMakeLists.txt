target_sources(gaitbench_sim PRIVATE depth_linearise.cc gl_projection.cc mesh_clusters.cc osmesa_renderer.cc)
