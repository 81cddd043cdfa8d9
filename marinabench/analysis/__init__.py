"""What comparisons mean: metrics from step logs, statistical tests, seed aggregates, FLOPs, the report and its figures. Reads logs and manifests only."""
