"""Dynamics: the MJCF export and the MuJoCo simulation (the mujoco extra)."""
