# Generated site 43 (seed 1): estuary harbour, coast facing 272 deg, 9 camera(s) and 6 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-043
description: 'Generated site 43 (seed 1): estuary harbour, coast facing 272 deg, 9 camera(s) and 6 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -66.5410915, lat_deg: -18.5842882}
land_file: gen-s1-043_land.geojson
domain: {lon_min_deg: -66.5501792, lat_min_deg: -18.5941489, lon_max_deg: -66.5320048, lat_max_deg: -18.5744271}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 189.4
    points:
    - [-66.5410899, -18.5821396]
    - [-66.4970964, -18.5838171]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -66.5384889, lat_deg: -18.5864714, height_m: 22.5, yaw_deg: 280.5, pitch_deg: 7.2,
  fx_px: 480.1, fy_px: 480.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -66.5384172, lat_deg: -18.5864732, height_m: 20.9, yaw_deg: 276.7, pitch_deg: 6.7,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -66.5386841, lat_deg: -18.5870212, height_m: 31.6, yaw_deg: 286.9, pitch_deg: 1.9,
  fx_px: 1330.3, fy_px: 1330.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -66.5385502, lat_deg: -18.5871988, height_m: 33.2, yaw_deg: 290.7, pitch_deg: 1.9,
  fx_px: 1173.0, fy_px: 1173.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -66.5384032, lat_deg: -18.5794105, height_m: 16.4, yaw_deg: 306.2, pitch_deg: 4.4,
  fx_px: 611.4, fy_px: 611.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -66.5382543, lat_deg: -18.5859036, height_m: 11.1, yaw_deg: 291.5, pitch_deg: 3.1,
  fx_px: 1293.7, fy_px: 1293.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -66.5385431, lat_deg: -18.5894485, height_m: 9.6, yaw_deg: 304.1, pitch_deg: 6.3,
  fx_px: 1695.6, fy_px: 1695.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -66.5382608, lat_deg: -18.5800581, height_m: 17.0, yaw_deg: 275.2, pitch_deg: 8.0,
  fx_px: 702.8, fy_px: 702.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -66.5386686, lat_deg: -18.5888868, height_m: 16.7, yaw_deg: 239.1, pitch_deg: 3.7,
  fx_px: 1619.5, fy_px: 1619.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -66.5408278, lat_deg: -18.5810939, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: -66.5369591, lat_deg: -18.5811731, height_m: 5.5}
- {type: lidar, name: lidar_3, lon_deg: -66.5370826, lat_deg: -18.580953, height_m: 5.2}
- {type: lidar, name: lidar_4, lon_deg: -66.53754, lat_deg: -18.5812272, height_m: 6.2}
- {type: lidar, name: lidar_5, lon_deg: -66.5409165, lat_deg: -18.583202, height_m: 4.9}
- {type: lidar, name: lidar_6, lon_deg: -66.5386574, lat_deg: -18.583589, height_m: 5.5}
