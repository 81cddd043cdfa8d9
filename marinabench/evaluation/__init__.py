"""Matched-seed rollouts of selectors into parquet step logs: planning, executors, the logs' integrity, measurement logs, replay."""
