# Seed 002: a walker with two Kinect v1 sensors, C1 on the upper body (torso, arms, upper thighs)
# and C2 looking down at the feet, and odometry on the wheels (the paper's Wiimote sensors). The
# paper gives no mount poses: C1 sits on a mast 1.25 m up at the front of the frame, facing the
# user and pitched 20 deg down, about 1 m from the chest (beyond the 0.8 m minimum range), so
# shoulders to thighs fill its view; C2 sits 0.80 m up, pitched 50 deg down at the feet (as in
# rollator_kinect_feet). Both at 30 Hz (the paper's 30 Hz model update). Not modelled: the two
# Kinects' IR patterns interfering.
name: walker_dual_kinect
seed: 1
duration_s: 10
gt_rate_hz: 100
subject: {sex: male, height_m: 1.75, mass_kg: 75}
motion:
  type: rollator_walk
  speed_mps: 0.6
  step_width_m: 0.12
  pattern: normal
  variability: 0
rollator:
  subject_distance_m: 0.30
sensors:
  kinect_c1:
    type: kinect_v1
    mount: rollator
    xyz_m: [0.62, 0.0, 1.25]
    rpy_deg: [0, 20, 180]
    resolution: [640, 480]
    rate_hz: 30
    noise: true
  kinect_c2:
    type: kinect_v1
    mount: rollator
    xyz_m: [0.50, 0.0, 0.80]
    rpy_deg: [0, 50, 180]
    resolution: [640, 480]
    rate_hz: 30
    noise: true
  odometry:
    type: wheel_odometer
    mount: rollator
    rate_hz: 100
    noise: true
targets: []
