# Where things are in the simulated dressing scene, for the controller side and for people.
# Frame: the robot base frame (panda_link0) is the world frame, x forward, z up [m].
# The floor is at z = -0.75 (the robot stands on a 0.75 m pedestal). The person sits facing the
# robot (torso forward axis = -x), their left shoulder joint at person_shoulder_in_base_m, left arm
# held out toward the robot's right side. The dressing path runs hand -> wrist -> elbow ->
# shoulder; the TCP travels cuff_offset_m above each keypoint with the gripper pointing down
# (TCP z = -z of the base, TCP y along the horizontal part of hand -> shoulder, so the fingers
# close across the top edge of the sleeve opening).
#
# The keypoints below are the ground truth at the start of a trial for each posture of
# models/person/postures.yaml with models/scene/sim.yaml (a test keeps them in step with the
# model); during a trial the controller must use the pose stream, which is noisy, delayed and
# follows the arm when it moves. start_q_rad is the joint pose the simulation starts in (TCP on
# the hand keypoint plus the cuff offset).
person_shoulder_in_base_m: [0.66, 0.14, 0.22]
person_facing_yaw_rad: 3.141592653589793
cuff_offset_m: [0.0, 0.0, 0.075]
floor_z_m: -0.75
postures:
  elbow_flexion:
    hand_m: [0.2107, -0.2320, 0.0617]
    wrist_m: [0.2959, -0.2059, 0.0948]
    elbow_m: [0.5375, -0.1226, 0.1424]
    shoulder_m: [0.6600, 0.1400, 0.2200]
    start_q_rad: [-0.0272, -0.4524, -1.0100, -2.9507, -0.7481, 2.5662, -1.8037]
  forearm_pronation:
    hand_m: [0.2150, -0.3117, 0.0946]
    wrist_m: [0.2807, -0.2472, 0.1178]
    elbow_m: [0.4905, -0.1020, 0.1679]
    shoulder_m: [0.6600, 0.1400, 0.2200]
    start_q_rad: [0.3034, -0.8288, -1.3862, -2.6960, -1.0524, 2.1549, -1.8076]
  neutral:
    hand_m: [0.2426, -0.3487, 0.1072]
    wrist_m: [0.3089, -0.2827, 0.1234]
    elbow_m: [0.4905, -0.1020, 0.1679]
    shoulder_m: [0.6600, 0.1400, 0.2200]
    start_q_rad: [0.4703, -0.8862, -1.4613, -2.5433, -1.0654, 2.0656, -1.8685]
  shoulder_adduction_internal_rotation:
    hand_m: [0.2191, -0.2529, -0.0498]
    wrist_m: [0.2859, -0.2047, -0.0026]
    elbow_m: [0.4812, -0.0731, 0.1076]
    shoulder_m: [0.6600, 0.1400, 0.2200]
    start_q_rad: [0.7272, -0.8794, -1.9816, -2.7222, -1.6010, 2.3569, -1.3427]
  wrist_flexion:
    hand_m: [0.2220, -0.2841, 0.0591]
    wrist_m: [0.2797, -0.2481, 0.1255]
    elbow_m: [0.4905, -0.1020, 0.1679]
    shoulder_m: [0.6600, 0.1400, 0.2200]
    start_q_rad: [0.3786, -0.7556, -1.4850, -2.7554, -1.1225, 2.2812, -1.6939]
