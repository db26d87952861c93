comment: >-
  PLACEHOLDER calibration: nominal values (tare 8000 counts, 1000 counts/N) that match
  the emulated board. Replace with the lab's values: 'prismgen hw calibrate tare' with
  the wires unloaded, then 'prismgen hw calibrate gain --wire W --loads ...' per sensor.
board_id: 1
formula: tension_n = gain_n_per_count * (raw_counts - offset_counts)
channels:
  a1: {offset_counts: 8000.0, gain_n_per_count: 0.001}
  a2: {offset_counts: 8000.0, gain_n_per_count: 0.001}
  a3: {offset_counts: 8000.0, gain_n_per_count: 0.001}
  p1: {offset_counts: 8000.0, gain_n_per_count: 0.001}
  p2: {offset_counts: 8000.0, gain_n_per_count: 0.001}
  p3: {offset_counts: 8000.0, gain_n_per_count: 0.001}
  s: {offset_counts: 8000.0, gain_n_per_count: 0.001}
