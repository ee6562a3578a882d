target_sources(gaitbench_sim PRIVATE anthropometry.cc body_mesh.cc skeleton.cc body25_landmarks.cc)
