# Camera presets for off-screen renders (rad::render). Distances in metres, angles in degrees.
# azimuth_deg turns about world z (0 looks along +x, 90 along +y); elevation_deg < 0 looks down.
# A preset with track_body aims at that body's origin plus track_offset when the model has the
# body, and at the fixed lookat otherwise.
cameras:
  side:
    lookat: [0.4, 0.0, 0.7]
    distance_m: 2.4
    azimuth_deg: 90
    elevation_deg: -15
  front:
    lookat: [0.4, 0.0, 0.7]
    distance_m: 2.4
    azimuth_deg: 180
    elevation_deg: -15
  arm:
    lookat: [0.6, 0.2, 0.8]
    distance_m: 0.9
    azimuth_deg: 135
    elevation_deg: -25
    track_body: left_forearm
    track_offset: [0.0, 0.0, 0.0]
