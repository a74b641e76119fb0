# Camera presets for off-screen renders (rad::render). Distances in metres, angles in degrees.
# azimuth_deg turns about world z (0 looks along +x, 90 along +y); elevation_deg < 0 looks down.
# The dressing scene puts the robot base at the origin and the person's left shoulder near
# (0.6, 0.2, 0.2), facing the robot (-x).
# Each preset uses, in order of preference: model_camera (a <camera> of the MJCF) when the model
# has it; track_body (aim at that body's origin plus track_offset) when the model has the body;
# otherwise the fixed lookat.
cameras:
  side:
    lookat: [0.35, 0.1, 0.25]
    distance_m: 2.4
    azimuth_deg: 90
    elevation_deg: -15
  front:
    lookat: [0.35, 0.1, 0.25]
    distance_m: 2.4
    azimuth_deg: 0
    elevation_deg: -20
  arm:
    lookat: [0.5, 0.15, 0.1]
    distance_m: 0.8
    azimuth_deg: 45
    elevation_deg: -30
    track_body: person_forearm
    track_offset: [0.0, 0.0, 0.0]
