# Generated site 7 (seed 1): open harbour, coast facing 95 deg, 11 camera(s) and 6 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-007
description: 'Generated site 7 (seed 1): open harbour, coast facing 95 deg, 11 camera(s) and 6 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 41.9566917, lat_deg: 17.373752}
land_file: gen-s1-007_land.geojson
domain: {lon_min_deg: 41.9469306, lat_min_deg: 17.3642762, lon_max_deg: 41.9664538, lat_max_deg: 17.3832273}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 257.8
    points:
    - [41.9547531, 17.3742571]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 41.9540451, lat_deg: 17.3791866, height_m: 19.7, yaw_deg: 106.0, pitch_deg: 7.8,
  fx_px: 2387.2, fy_px: 2387.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 41.9537236, lat_deg: 17.379268, height_m: 18.7, yaw_deg: 103.5, pitch_deg: 8.0,
  fx_px: 2206.0, fy_px: 2206.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 41.9537212, lat_deg: 17.3797291, height_m: 19.8, yaw_deg: 102.4, pitch_deg: 7.4,
  fx_px: 2309.3, fy_px: 2309.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 41.9534857, lat_deg: 17.3737963, height_m: 14.9, yaw_deg: 80.1, pitch_deg: 2.4,
  fx_px: 460.0, fy_px: 460.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 41.9534564, lat_deg: 17.3738361, height_m: 16.8, yaw_deg: 76.3, pitch_deg: 1.5,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 41.9528788, lat_deg: 17.3697467, height_m: 12.3, yaw_deg: 121.3, pitch_deg: 5.2,
  fx_px: 1538.2, fy_px: 1538.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 41.9533913, lat_deg: 17.3719805, height_m: 30.8, yaw_deg: 129.5, pitch_deg: 5.7,
  fx_px: 1736.0, fy_px: 1736.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 41.9536382, lat_deg: 17.3751011, height_m: 12.1, yaw_deg: 108.6, pitch_deg: 5.3,
  fx_px: 649.6, fy_px: 649.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 41.9535455, lat_deg: 17.3750733, height_m: 22.7, yaw_deg: 122.8, pitch_deg: 4.5,
  fx_px: 2015.4, fy_px: 2015.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 41.9538509, lat_deg: 17.3780597, height_m: 19.6, yaw_deg: 89.4, pitch_deg: 4.3,
  fx_px: 459.1, fy_px: 459.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 41.9532603, lat_deg: 17.3713026, height_m: 15.6, yaw_deg: 94.4, pitch_deg: 5.5,
  fx_px: 1296.6, fy_px: 1296.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 41.9557348, lat_deg: 17.3741702, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: 41.9537015, lat_deg: 17.3748946, height_m: 7.6}
- {type: lidar, name: lidar_3, lon_deg: 41.9535929, lat_deg: 17.3758142, height_m: 5.0}
- {type: lidar, name: lidar_4, lon_deg: 41.9532938, lat_deg: 17.3757073, height_m: 5.7}
- {type: lidar, name: lidar_5, lon_deg: 41.9536047, lat_deg: 17.3761646, height_m: 5.5}
- {type: lidar, name: lidar_6, lon_deg: 41.9537688, lat_deg: 17.3775552, height_m: 5.1}
