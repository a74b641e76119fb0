# Robot settings whose reflex would fire before the snag strategy: the dry run must refuse them.
collision_behavior:
  upper_force: [30, 30, 30, 30, 30, 30]
  lower_force: [20, 20, 20, 20, 20, 20]
