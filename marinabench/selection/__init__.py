"""Sensor selectors: the protocol, the baselines, EIG, subsets and budgets, the sensor-set policy, loading trained policies."""
