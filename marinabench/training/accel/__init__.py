"""Speed-only parts of training, off unless asked for."""
