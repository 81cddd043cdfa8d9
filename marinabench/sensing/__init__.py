"""Sensor models: pinhole cameras and 360-degree LiDARs, detection probability and noise, day and night, power draw, and the fused sensing kernels."""
