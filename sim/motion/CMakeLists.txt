target_sources(gaitbench_sim PRIVATE foot_contact.cc gait_events.cc gait_path.cc gait_shape.cc joint_angles.cc leg_ik.cc periodic_curve.cc walking_gait.cc)
target_sources(gaitbench_sim PRIVATE running_gait.cc seated_reach.cc)
