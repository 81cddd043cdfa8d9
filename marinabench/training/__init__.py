"""PPO training of sensor-selection policies, bottom to top: ``config`` (TrainConfig, presets), ``sites`` (many-site
runs), ``validation``, ``accel`` (speed-ups, through its one entry), ``ppo`` (env and model), ``checkpoints``,
``callbacks``, ``train`` (one run), ``seeds`` (one run per seed)."""
