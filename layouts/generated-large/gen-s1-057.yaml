# Generated site 57 (seed 1): basin harbour, coast facing 40 deg, 4 camera(s) and 1 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-057
description: 'Generated site 57 (seed 1): basin harbour, coast facing 40 deg, 4 camera(s) and 1 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 176.4367534, lat_deg: 30.3929998}
land_file: gen-s1-057_land.geojson
domain: {lon_min_deg: 176.4250675, lat_min_deg: 30.3847195, lon_max_deg: 176.4484413, lat_max_deg: 30.4012791}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 270.2
    points:
    - [176.435278, 30.3926737]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 176.439289, lat_deg: 30.3879211, height_m: 17.7, yaw_deg: 72.7, pitch_deg: 3.5,
  fx_px: 1326.8, fy_px: 1326.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 176.4394051, lat_deg: 30.3878001, height_m: 18.3, yaw_deg: 64.5, pitch_deg: 3.8,
  fx_px: 1240.8, fy_px: 1240.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 176.429379, lat_deg: 30.3943152, height_m: 12.8, yaw_deg: 42.7, pitch_deg: 3.6,
  fx_px: 589.7, fy_px: 589.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 176.4387459, lat_deg: 30.3883598, height_m: 28.5, yaw_deg: 20.3, pitch_deg: 7.9,
  fx_px: 1744.8, fy_px: 1744.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 176.435476, lat_deg: 30.3948192, height_m: 5.1}
