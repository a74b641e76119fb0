# Left-arm postures of the seated participant. The angles are modelling choices (no measured
# patient data): they exaggerate the typical features of post-stroke spasticity enough to change
# the dressing path, while keeping the whole path reachable with the gripper pointing down.
#
# Reference (all zero): arm hanging at the side, palm facing the thigh.
#   shoulder_abduction_deg           arm raised sideways in the frontal plane (90 = horizontal)
#   shoulder_horizontal_flexion_deg  raised arm swung forward in the horizontal plane
#   shoulder_internal_rotation_deg   rotation about the humerus, forearm turning down/inward
#   elbow_flexion_deg                forearm bent toward the front (0 = straight)
#   forearm_pronation_deg            rotation about the forearm (negative = supination)
#   wrist_flexion_deg                hand bent toward the palm
postures:
  neutral:
    description: relaxed arm held out to the side and a little forward, elbow nearly straight
    shoulder_abduction_deg: 80
    shoulder_horizontal_flexion_deg: 35
    shoulder_internal_rotation_deg: 0
    elbow_flexion_deg: 10
    forearm_pronation_deg: 0
    wrist_flexion_deg: 0
  shoulder_adduction_internal_rotation:
    description: arm held closer to the body and rotated inward; the path runs lower and steeper
    shoulder_abduction_deg: 68
    shoulder_horizontal_flexion_deg: 40
    shoulder_internal_rotation_deg: 15
    elbow_flexion_deg: 15
    forearm_pronation_deg: 10
    wrist_flexion_deg: 5
  elbow_flexion:
    description: flexor tone keeps the elbow bent; the path turns at the elbow
    shoulder_abduction_deg: 75
    shoulder_horizontal_flexion_deg: 25
    shoulder_internal_rotation_deg: 0
    elbow_flexion_deg: 45
    forearm_pronation_deg: 0
    wrist_flexion_deg: 10
  forearm_pronation:
    description: forearm turned palm-down and held there; the hand's flat side faces the sleeve
    shoulder_abduction_deg: 80
    shoulder_horizontal_flexion_deg: 35
    shoulder_internal_rotation_deg: 5
    elbow_flexion_deg: 20
    forearm_pronation_deg: 70
    wrist_flexion_deg: 10
  wrist_flexion:
    description: wrist and fingers curled toward the palm; the hand drops below the forearm
    shoulder_abduction_deg: 80
    shoulder_horizontal_flexion_deg: 35
    shoulder_internal_rotation_deg: 0
    elbow_flexion_deg: 20
    forearm_pronation_deg: 0
    wrist_flexion_deg: 35
