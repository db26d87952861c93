# Classic single-stage Snelson tensegrity prism, p = 3 (springs, bars on joints at the base),
# generated with: prismgen new prism --sides 3 --stages 1 --pattern snelson --name snelson_p3
name: snelson_p3
metadata:
  source: "prismgen.model.families.prism(sides=3, stages=1, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. initial_guess is a geometric guess (bar lengths exact), not an equilibrium. See docs/topology-format.md, 'Families'."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [-0.129903810568, 0.225, 0.0]
      n03: [-0.129903810568, -0.225, 0.0]
bars:
  b11: {ends: [n01, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n02, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n03, n13], length: 1.0, mass: 0.18, stage: 1}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 1800.0, rest_length: 0.36000000000000004, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 1800.0, rest_length: 0.3600000000000018, kind: top}
  t1_3: {route: [n13, n11], law: spring, stiffness: 1800.0, rest_length: 0.3600000000000018, kind: top}
  v1_1: {route: [n11, n03], law: spring, stiffness: 1800.0, rest_length: 0.700250533899621, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 1800.0, rest_length: 0.7002505338989178, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 1800.0, rest_length: 0.7002505338989178, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length]
initial_guess:
  nodes:
    n11: [-0.225, -0.129903810568, 0.864919979241]
    n12: [0.225, -0.129903810568, 0.86491997924]
    n13: [0.0, 0.259807621135, 0.86491997924]
