"""Plots (matplotlib) and mesh export (trimesh)."""
