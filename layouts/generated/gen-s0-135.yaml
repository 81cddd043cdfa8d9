# Generated site 135 (seed 0): estuary harbour, coast facing 120 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-135
description: 'Generated site 135 (seed 0): estuary harbour, coast facing 120 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -122.4492699, lat_deg: 21.3252561}
land_file: gen-s0-135_land.geojson
domain: {lon_min_deg: -122.4598382, lat_min_deg: 21.3157771, lon_max_deg: -122.4387003, lat_max_deg: 21.3347343}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 155.6
    points:
    - [-122.4503121, 21.3247005]
    - [-122.4886118, 21.345795]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -122.4563675, lat_deg: 21.3200066, height_m: 14.2, yaw_deg: 119.3, pitch_deg: 6.7,
  fx_px: 1560.2, fy_px: 1560.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -122.4538301, lat_deg: 21.3236988, height_m: 8.8, yaw_deg: 119.5, pitch_deg: 5.0,
  fx_px: 2114.8, fy_px: 2114.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -122.4503536, lat_deg: 21.3293144, height_m: 8.7, yaw_deg: 145.6, pitch_deg: 6.5,
  fx_px: 726.1, fy_px: 726.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -122.4511731, lat_deg: 21.3276864, height_m: 10.7, yaw_deg: 86.0, pitch_deg: 3.1,
  fx_px: 2137.7, fy_px: 2137.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -122.4537779, lat_deg: 21.3237818, height_m: 19.1, yaw_deg: 104.7, pitch_deg: 4.3,
  fx_px: 570.2, fy_px: 570.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -122.4538532, lat_deg: 21.3257023, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: -122.4509071, lat_deg: 21.3241621, height_m: 4.4}
