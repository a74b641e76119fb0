seed: [1, 2]
robot: {seed_q_rad: "home", start_at_hand: maybe}
snags: {ring: 1}
