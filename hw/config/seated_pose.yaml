# A seated person's left arm held out toward the robot's left, in the robot base frame [m].
# Measure these on the day (tape measure from the robot base, or one camera capture): the dry run
# checks that every waypoint built from them is reachable before the arm moves.
hand: [0.50, 0.29, 0.35]       # middle of the hand
wrist: [0.50, 0.20, 0.35]      # LWRS
elbow: [0.50, -0.06, 0.35]     # LELB
shoulder: [0.50, -0.36, 0.40]  # LSHO
