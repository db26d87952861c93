"""The robot as data: the topology, its YAML schema and loader, the families' geometry, the
registry, rotations, and the rule book of cable quantities.
"""
