"""Gymnasium and Stable-Baselines3 environments over the batched simulator: single, vectorised, subset-action, multi-site; frame rendering."""
