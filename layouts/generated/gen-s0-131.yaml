# Generated site 131 (seed 0): open harbour, coast facing 104 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-131
description: 'Generated site 131 (seed 0): open harbour, coast facing 104 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -58.7359612, lat_deg: -16.3484607}
land_file: gen-s0-131_land.geojson
domain: {lon_min_deg: -58.7476127, lat_min_deg: -16.3572522, lon_max_deg: -58.7243107, lat_max_deg: -16.3396686}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 260.2
    points:
    - [-58.7382032, -16.3520142]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -58.7387599, lat_deg: -16.349351, height_m: 19.5, yaw_deg: 110.5, pitch_deg: 3.1,
  fx_px: 611.2, fy_px: 611.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -58.7392131, lat_deg: -16.351103, height_m: 18.4, yaw_deg: 87.4, pitch_deg: 7.4,
  fx_px: 489.4, fy_px: 489.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -58.7401612, lat_deg: -16.3541394, height_m: 25.1, yaw_deg: 83.9, pitch_deg: 3.9,
  fx_px: 755.6, fy_px: 755.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -58.7385343, lat_deg: -16.3487778, height_m: 16.2, yaw_deg: 101.8, pitch_deg: 2.4,
  fx_px: 2577.6, fy_px: 2577.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -58.7368741, lat_deg: -16.3439505, height_m: 15.0, yaw_deg: 104.0, pitch_deg: 7.9,
  fx_px: 1849.7, fy_px: 1849.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -58.7390664, lat_deg: -16.3504919, height_m: 28.3, yaw_deg: 128.6, pitch_deg: 3.6,
  fx_px: 1284.7, fy_px: 1284.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -58.7372296, lat_deg: -16.3522482, height_m: 7.4}
