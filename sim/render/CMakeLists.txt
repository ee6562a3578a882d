target_sources(gaitbench_sim PRIVATE depth_linearise.cc flat_rectangle.cc gl_projection.cc mesh_clusters.cc mesh_components.cc osmesa_renderer.cc prepared_mesh.cc)
