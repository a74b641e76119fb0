postures:
  neutral: {description: "arm hanging forward", shoulder_abduction_deg: 10}
  raised:
    shoulder_abduction_deg: 80
    elbow_flexion_deg: 20
    wrist_flexion_deg: -10
