motion: {dressing_speed_mps: fast, safe_retreat_m: [1, 2]}
pain: {enabled: maybe}
snag: {hybrid_max_attempts: 2.5}
