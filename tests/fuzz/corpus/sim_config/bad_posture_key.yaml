postures:
  ? [neutral, raised]
  : {shoulder_abduction_deg: 10}
