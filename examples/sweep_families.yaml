# 288 designs: P 3-8, L 1-3, two bar lengths, two base radii, two spring stiffnesses,
# both wirings.
#   prismgen sweep examples/sweep_families.yaml -o sweep_families
#   prismgen sweep examples/sweep_families.yaml -o sweep_families --scheduler tcp://HOST:8786
family: prism
grid:
  pattern: [paper, snelson]
  sides: [3, 4, 5, 6, 7, 8]
  stages: [1, 2, 3]
  bar_length: [0.9, 1.0]     # m
  radius: [0.2598076211353316, 0.3]  # m: base circumradius (the first is the paper's)
  stiffness: [1800, 3600]    # N/m: the paper's passives, the snelson springs (x L)
workspace: {servo_range_m: 0.004, steps: 3, max_points: 1024}
