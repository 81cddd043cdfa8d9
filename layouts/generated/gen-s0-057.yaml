# Generated site 57 (seed 0): estuary harbour, coast facing 4 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-057
description: 'Generated site 57 (seed 0): estuary harbour, coast facing 4 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -170.5515885, lat_deg: -50.0873496}
land_file: gen-s0-057_land.geojson
domain: {lon_min_deg: -170.5685578, lat_min_deg: -50.0970373, lon_max_deg: -170.5346261, lat_max_deg: -50.0776594}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 185.1
    points:
    - [-170.5462748, -50.0884667]
    - [-170.5517213, -50.1345449]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -170.5528132, lat_deg: -50.0910336, height_m: 31.5, yaw_deg: 358.6, pitch_deg: 2.5,
  fx_px: 1162.2, fy_px: 1162.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -170.5510926, lat_deg: -50.091061, height_m: 15.7, yaw_deg: 21.7, pitch_deg: 5.0,
  fx_px: 695.9, fy_px: 695.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -170.557105, lat_deg: -50.0906105, height_m: 24.9, yaw_deg: 357.4, pitch_deg: 5.5,
  fx_px: 455.3, fy_px: 455.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -170.5438939, lat_deg: -50.0913592, height_m: 22.6, yaw_deg: 2.6, pitch_deg: 5.6,
  fx_px: 464.1, fy_px: 464.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -170.5568849, lat_deg: -50.0906542, height_m: 23.1, yaw_deg: 37.1, pitch_deg: 2.9,
  fx_px: 2025.5, fy_px: 2025.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -170.5570549, lat_deg: -50.0907204, height_m: 10.7, yaw_deg: 9.9, pitch_deg: 5.6,
  fx_px: 752.4, fy_px: 752.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -170.5411299, lat_deg: -50.0913016, height_m: 22.7, yaw_deg: 351.2, pitch_deg: 2.8,
  fx_px: 2019.1, fy_px: 2019.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -170.5478458, lat_deg: -50.0885973, height_m: 7.6}
