"""The robot as data: the topology, its YAML schema and loader, the families' geometry, the
registry, rotations, the rule book of cable quantities and bounds (quantities), and the
one `--set` parser and rig actuation (overrides).
"""
