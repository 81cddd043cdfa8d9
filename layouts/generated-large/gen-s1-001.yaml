# Generated site 1 (seed 1): estuary harbour, coast facing 7 deg, 12 camera(s) and 4 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-001
description: 'Generated site 1 (seed 1): estuary harbour, coast facing 7 deg, 12 camera(s) and 4 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 40.2825505, lat_deg: 0.9159192}
land_file: gen-s1-001_land.geojson
domain: {lon_min_deg: 40.273903, lat_min_deg: 0.90668, lon_max_deg: 40.2911981, lat_max_deg: 0.9251583}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 196.2
    points:
    - [40.2801059, 0.9158941]
    - [40.2753761, 0.8759125]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 40.2870167, lat_deg: 0.9111539, height_m: 21.2, yaw_deg: 21.4, pitch_deg: 4.3,
  fx_px: 2088.2, fy_px: 2088.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 40.2867138, lat_deg: 0.9109422, height_m: 22.7, yaw_deg: 15.6, pitch_deg: 4.4,
  fx_px: 1955.3, fy_px: 1955.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 40.2870322, lat_deg: 0.9109173, height_m: 20.3, yaw_deg: 32.8, pitch_deg: 4.5,
  fx_px: 1972.9, fy_px: 1972.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 40.2869945, lat_deg: 0.9111178, height_m: 23.0, yaw_deg: 28.8, pitch_deg: 4.4,
  fx_px: 1775.4, fy_px: 1775.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 40.2764969, lat_deg: 0.9121825, height_m: 20.2, yaw_deg: 35.1, pitch_deg: 3.3,
  fx_px: 1536.8, fy_px: 1536.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 40.2766216, lat_deg: 0.911748, height_m: 20.7, yaw_deg: 37.2, pitch_deg: 2.8,
  fx_px: 1690.6, fy_px: 1690.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 40.2824384, lat_deg: 0.9121543, height_m: 17.1, yaw_deg: 19.7, pitch_deg: 6.1,
  fx_px: 633.5, fy_px: 633.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 40.2874946, lat_deg: 0.911236, height_m: 15.7, yaw_deg: 6.3, pitch_deg: 6.3,
  fx_px: 1941.3, fy_px: 1941.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 40.2769382, lat_deg: 0.9121478, height_m: 21.5, yaw_deg: 37.9, pitch_deg: 6.1,
  fx_px: 575.5, fy_px: 575.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 40.2884087, lat_deg: 0.9113112, height_m: 12.1, yaw_deg: 31.2, pitch_deg: 5.1,
  fx_px: 624.8, fy_px: 624.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 40.2808236, lat_deg: 0.9124683, height_m: 20.1, yaw_deg: 356.7, pitch_deg: 7.0,
  fx_px: 634.6, fy_px: 634.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 40.2771745, lat_deg: 0.9122293, height_m: 26.2, yaw_deg: 333.8, pitch_deg: 7.8,
  fx_px: 1372.1, fy_px: 1372.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 40.2807285, lat_deg: 0.9111224, height_m: 5.4}
- {type: lidar, name: lidar_2, lon_deg: 40.2811748, lat_deg: 0.9155565, height_m: 5.9}
- {type: lidar, name: lidar_3, lon_deg: 40.2812012, lat_deg: 0.9154424, height_m: 6.7}
- {type: lidar, name: lidar_4, lon_deg: 40.2789882, lat_deg: 0.9158186, height_m: 6.6}
