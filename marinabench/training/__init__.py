"""PPO training of sensor-selection policies: presets, callbacks, validation checkpoint selection."""
