# Classic single-stage Snelson tensegrity prism, p = 4 (springs, bars on joints at the base),
# generated with: prismgen new prism --sides 4 --stages 1 --pattern snelson --name snelson_p4
name: snelson_p4
metadata:
  source: "prismgen.model.families.prism(sides=4, stages=1, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. initial_guess is a geometric guess (bar lengths exact), not an equilibrium. See docs/topology-format.md, 'Families'."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.0, 0.259807621135, 0.0]
      n03: [-0.259807621135, 0.0, 0.0]
      n04: [0.0, -0.259807621135, 0.0]
bars:
  b11: {ends: [n01, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n02, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n03, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n04, n14], length: 1.0, mass: 0.18, stage: 1}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 1800.0, rest_length: 0.2939387691344, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 1800.0, rest_length: 0.2939387691344, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 1800.0, rest_length: 0.2939387691344, kind: top}
  t1_4: {route: [n14, n11], law: spring, stiffness: 1800.0, rest_length: 0.2939387691344, kind: top}
  v1_1: {route: [n11, n04], law: spring, stiffness: 1800.0, rest_length: 0.719591514827433, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 1800.0, rest_length: 0.719591514827433, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 1800.0, rest_length: 0.719591514827433, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 1800.0, rest_length: 0.719591514827433, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length]
initial_guess:
  nodes:
    n11: [-0.183711730709, -0.183711730709, 0.877234623428]
    n12: [0.183711730709, -0.183711730709, 0.877234623428]
    n13: [0.183711730709, 0.183711730709, 0.877234623428]
    n14: [-0.183711730709, 0.183711730709, 0.877234623428]
