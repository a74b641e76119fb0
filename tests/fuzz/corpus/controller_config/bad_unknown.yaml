motion: {dressing_speed: 0.05}
