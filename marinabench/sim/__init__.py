"""The batched simulator: truth playback, matched sensor draws, the tracker, reward, observation features."""
