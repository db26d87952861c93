"""prismgen: statics of prismatic tensegrity robots, from YAML to generated NumPy code."""

__version__ = "0.1.0"
