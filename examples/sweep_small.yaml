# A small design sweep: `prismgen sweep examples/sweep_small.yaml -o sweep_small`
family: prism
pattern: paper
grid: {sides: [3, 4], stages: [1, 2], bar_length: [0.9, 1.0]}
workspace: {servo_range_m: 0.004, steps: 5}
