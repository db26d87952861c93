# Bad topology: the file is a list, not a mapping.
# expect-field: none
# expect-message: expected a mapping at the top level
- name: a list  # <-- error
- is not a topology
