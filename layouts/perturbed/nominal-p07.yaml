# Zero-shot perturbation 7 (seed 0) of layout 'nominal': cam_marina yaw -2.6 deg, height -5.7 m; cam_west yaw +6.9 deg, height +0.9 m; cam_east yaw +1.0 deg, height +2.5 m; lidar_entrance moved 6.7 m; lidar_basin moved 38.2 m
name: nominal-p07
anchor: {lon_deg: 33.9915, lat_deg: 34.9815}
land_file: ../nominal_land.geojson
zones:
- id: 1
  name: marina basin and entrance
  polygon:
  - [33.9935808, 34.9792465]
  - [33.9935809, 34.9833028]
  - [33.9888715, 34.9833027]
  - [33.9888716, 34.9792465]
- id: 2
  name: near-shore approach
  polygon:
  - [33.9986183, 34.9765422]
  - [33.998619, 34.9846546]
  - [33.9849286, 34.9846547]
  - [33.9849293, 34.9765422]
- id: 3
  name: far field offshore
  polygon:
  - [34.0024505, 34.9711336]
  - [34.0024523, 34.9846544]
  - [33.9805477, 34.9846544]
  - [33.9805495, 34.9711336]
sensors:
- {type: camera, name: cam_marina, lon_deg: 33.9891453, lat_deg: 34.9828701, height_m: 9.2659028038263,
  yaw_deg: 137.36277042504668, pitch_deg: 15.0, fx_px: 400.0, fy_px: 400.0, cx_px: 640.0, cy_px: 360.0,
  width_px: 1280, height_px: 720, p_detect: 0.95, pixel_sigma_px: 1.0, sigma_range_scale_m: 500.0, horizon_gain: 2.0,
  horizon_scale_px: 20.0, min_length_px: 6.0}
- {type: camera, name: cam_west, lon_deg: 33.9838335, lat_deg: 34.9833476, height_m: 30.918242152392487,
  yaw_deg: 156.8627682768572, pitch_deg: 1.0, fx_px: 1500.0, fy_px: 1500.0, cx_px: 960.0, cy_px: 540.0,
  width_px: 1920, height_px: 1080, p_detect: 0.95, pixel_sigma_px: 1.0, sigma_range_scale_m: 500.0, horizon_gain: 2.0,
  horizon_scale_px: 20.0, min_length_px: 6.0}
- {type: camera, name: cam_east, lon_deg: 33.9991664, lat_deg: 34.9821758, height_m: 27.53268380026415,
  yaw_deg: 200.99277478579234, pitch_deg: 1.0, fx_px: 1500.0, fy_px: 1500.0, cx_px: 960.0, cy_px: 540.0,
  width_px: 1920, height_px: 1080, p_detect: 0.95, pixel_sigma_px: 1.0, sigma_range_scale_m: 500.0, horizon_gain: 2.0,
  horizon_scale_px: 20.0, min_length_px: 6.0}
- {type: lidar, name: lidar_entrance, lon_deg: 33.99329659, lat_deg: 34.98021046, height_m: 6.0, max_range_m: 150.0,
  vfov_min_deg: -15.0, vfov_max_deg: 15.0, sigma_range_m: 0.5, sigma_bearing_deg: 0.5, p_detect: 0.99}
- {type: lidar, name: lidar_basin, lon_deg: 33.99113375, lat_deg: 34.98206477, height_m: 6.0, max_range_m: 150.0,
  vfov_min_deg: -15.0, vfov_max_deg: 15.0, sigma_range_m: 0.5, sigma_bearing_deg: 0.5, p_detect: 0.99}
description: 'Zero-shot perturbation 7 (seed 0) of layout ''nominal'': cam_marina yaw -2.6 deg, height
  -5.7 m; cam_west yaw +6.9 deg, height +0.9 m; cam_east yaw +1.0 deg, height +2.5 m; lidar_entrance moved
  6.7 m; lidar_basin moved 38.2 m'
stream_site: nominal
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
