"""The site: layout specs and checks, the local frame and land raster, coastline import, sensor sheets, site generation and perturbation, Dubins curves, route splits."""
