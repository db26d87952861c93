# Friction at the pulleys as a grid parameter: the paper's wiring, two stages, three mu.
#   prismgen sweep examples/sweep_friction.yaml -o sweep_friction
# mu is applied as `--friction MU` (every pulley contact, capstan). A design with mu > 0 adds
# the friction band of the top point's height (friction_band_z_min_m, _max_m); its stability,
# stiffness and workspace are the frictionless design's (designs.csv's friction_note).
family: prism
pattern: paper
grid: {sides: [3, 4], stages: [2], mu: [0, 0.1, 0.2]}
workspace: {servo_range_m: 0.004, steps: 3}
