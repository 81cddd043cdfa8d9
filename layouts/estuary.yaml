# Layout skeleton written by `marinabench layout import` from estuary.osm.
# Land: estuary_land.geojson (3 land polygon(s), 3 breakwater(s);
# 1.725 km2 of land in the 4.801 km2 box).
# TO DO: (1) set the three zones: the placeholders below are rules (near the example site, near the
# shore, the rest of the box); use rules or draw polygons ([lon, lat] rings). (2) Replace the two
# example sensors (placed by the import on the shore nearest the box centre, looking at the most
# sea) with yours (`marinabench layout sensors` converts an installer's sheet).
# Then: marinabench layout check --layout <this file>
name: estuary
description: "Stylised, fictional west-facing river estuary (NOT survey data): coast running north-south, river mouth between two jetties, a 200 m river leaving the box to the east with a marina basin on its south bank, a rocky islet offshore; 4 cameras, 2 LiDARs. Built by scripts/build_estuary_site.py with layout import, rule zones and layout sensors."
anchor: {lon_deg: -8.8436015, lat_deg: 41.6899990}   # origin of the local frame (the box centre): lon first
land_file: estuary_land.geojson   # relative to this file
domain: {lon_min_deg: -8.8580151, lat_min_deg: 41.6809941, lon_max_deg: -8.8291839, lat_max_deg: 41.6990030}   # the simulated box
raster_cell_m: 5.0               # land-mask cell size, 2-5 m
vessel: {length_m: 5.0, beam_m: 1.0}
zones:                           # rules: each zone takes what the zones before it left
  - {id: 1, name: river marina and jetty channel, rule: {of: line, points: [[-8.8404805, 41.69], [-8.8291894, 41.6899995]], within_m: 330}}
  - {id: 2, name: jetty approach, rule: {of: breakwaters, within_m: 600}}
  - {id: 3, name: open sea, rule: {of: rest}}
sensors:
- {type: camera, name: cam_headland_north, lon_deg: -8.84144167, lat_deg: 41.69342123, height_m: 28.0, yaw_deg: 235.0,
    pitch_deg: 1.0, fx_px: 1844.143, fy_px: 1844.143, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080,
    p_detect: 0.95, pixel_sigma_px: 1.0, sigma_range_scale_m: 500.0, horizon_gain: 2.0, horizon_scale_px: 20.0, min_length_px: 6.0,
    horizon_margin_deg: 0.1}
- {type: camera, name: cam_headland_south, lon_deg: -8.84120169, lat_deg: 41.68612835, height_m: 25.0, yaw_deg: 300.0,
    pitch_deg: 1.0, fx_px: 1844.143, fy_px: 1844.143, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080,
    p_detect: 0.95, pixel_sigma_px: 1.0, sigma_range_scale_m: 500.0, horizon_gain: 2.0, horizon_scale_px: 20.0, min_length_px: 6.0,
    horizon_margin_deg: 0.1}
- {type: camera, name: cam_jetty, lon_deg: -8.84374805, lat_deg: 41.6912604, height_m: 10.0, yaw_deg: 160.0, pitch_deg: 3.0,
    fx_px: 762.722, fy_px: 762.722, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, p_detect: 0.95, pixel_sigma_px: 1.0,
    sigma_range_scale_m: 500.0, horizon_gain: 2.0, horizon_scale_px: 20.0, min_length_px: 6.0, horizon_margin_deg: 0.1}
- {type: camera, name: cam_marina, lon_deg: -8.83147217, lat_deg: 41.68914392, height_m: 15.0, yaw_deg: 255.0, pitch_deg: 6.0,
    fx_px: 537.024, fy_px: 537.024, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, p_detect: 0.95, pixel_sigma_px: 1.0,
    sigma_range_scale_m: 500.0, horizon_gain: 2.0, horizon_scale_px: 20.0, min_length_px: 6.0, horizon_margin_deg: 0.1}
- {type: lidar, name: lidar_mouth, lon_deg: -8.84006037, lat_deg: 41.69100824, height_m: 6.0, max_range_m: 150.0,
    vfov_min_deg: -15.0, vfov_max_deg: 15.0, sigma_range_m: 0.5, sigma_bearing_deg: 0.5, p_detect: 0.99}
- {type: lidar, name: lidar_river, lon_deg: -8.83603638, lat_deg: 41.69090001, height_m: 6.0, max_range_m: 150.0,
    vfov_min_deg: -15.0, vfov_max_deg: 15.0, sigma_range_m: 0.5, sigma_bearing_deg: 0.5, p_detect: 0.99}
