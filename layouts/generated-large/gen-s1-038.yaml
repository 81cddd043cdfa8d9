# Generated site 38 (seed 1): basin harbour, coast facing 264 deg, 14 camera(s) and 7 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-038
description: 'Generated site 38 (seed 1): basin harbour, coast facing 264 deg, 14 camera(s) and 7 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 61.5239569, lat_deg: 48.3456908}
land_file: gen-s1-038_land.geojson
domain: {lon_min_deg: 61.5067146, lat_min_deg: 48.3392364, lon_max_deg: 61.5412036, lat_max_deg: 48.3521425}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 323.3
    points:
    - [61.5272228, 48.3448067]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 61.5281871, lat_deg: 48.3503871, height_m: 11.9, yaw_deg: 273.8, pitch_deg: 1.6,
  fx_px: 450.5, fy_px: 450.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 61.528398, lat_deg: 48.3501561, height_m: 14.1, yaw_deg: 280.1, pitch_deg: 1.1,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 61.5300763, lat_deg: 48.3413967, height_m: 33.1, yaw_deg: 268.9, pitch_deg: 2.3,
  fx_px: 566.0, fy_px: 566.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 61.530134, lat_deg: 48.3417303, height_m: 30.5, yaw_deg: 272.9, pitch_deg: 1.9,
  fx_px: 647.4, fy_px: 647.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 61.5299729, lat_deg: 48.3413279, height_m: 34.8, yaw_deg: 248.0, pitch_deg: 2.7,
  fx_px: 535.4, fy_px: 535.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 61.5300901, lat_deg: 48.3412915, height_m: 34.3, yaw_deg: 274.6, pitch_deg: 2.2,
  fx_px: 539.1, fy_px: 539.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 61.528914, lat_deg: 48.3482555, height_m: 20.5, yaw_deg: 283.6, pitch_deg: 3.8,
  fx_px: 1719.7, fy_px: 1719.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 61.5293829, lat_deg: 48.3462933, height_m: 34.5, yaw_deg: 245.4, pitch_deg: 5.0,
  fx_px: 629.4, fy_px: 629.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 61.529785, lat_deg: 48.3450694, height_m: 26.9, yaw_deg: 245.7, pitch_deg: 2.5,
  fx_px: 2114.1, fy_px: 2114.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 61.528906, lat_deg: 48.3484737, height_m: 8.3, yaw_deg: 275.0, pitch_deg: 6.0,
  fx_px: 1281.3, fy_px: 1281.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 61.5301567, lat_deg: 48.3431717, height_m: 16.9, yaw_deg: 280.3, pitch_deg: 4.9,
  fx_px: 2069.0, fy_px: 2069.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 61.5281745, lat_deg: 48.3504751, height_m: 11.1, yaw_deg: 282.9, pitch_deg: 6.0,
  fx_px: 558.9, fy_px: 558.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 61.5293417, lat_deg: 48.3464447, height_m: 29.5, yaw_deg: 237.4, pitch_deg: 6.0,
  fx_px: 499.4, fy_px: 499.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 61.5281629, lat_deg: 48.3508357, height_m: 13.2, yaw_deg: 246.9, pitch_deg: 2.9,
  fx_px: 747.0, fy_px: 747.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 61.5245279, lat_deg: 48.3432789, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: 61.5246425, lat_deg: 48.3428647, height_m: 4.6}
- {type: lidar, name: lidar_3, lon_deg: 61.5290995, lat_deg: 48.3474964, height_m: 4.6}
- {type: lidar, name: lidar_4, lon_deg: 61.5288905, lat_deg: 48.3476887, height_m: 5.3}
- {type: lidar, name: lidar_5, lon_deg: 61.5297888, lat_deg: 48.3438952, height_m: 7.0}
- {type: lidar, name: lidar_6, lon_deg: 61.5297653, lat_deg: 48.3448496, height_m: 6.4}
- {type: lidar, name: lidar_7, lon_deg: 61.5300508, lat_deg: 48.3449665, height_m: 6.3}
