"""The code behind ``marinabench bench ...``: commands that print numbers, never tests."""
