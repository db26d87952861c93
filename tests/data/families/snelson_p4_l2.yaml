name: snelson_p4_l2
metadata:
  source: "prismgen.model.families.prism(sides=4, stages=2, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; own actuation: stable, no bar collisions; 4-fold symmetric to 6.0e-17 m)."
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
  b21: {ends: [n11, n21], length: 1.0, mass: 0.18, stage: 2}
  b22: {ends: [n12, n22], length: 1.0, mass: 0.18, stage: 2}
  b23: {ends: [n13, n23], length: 1.0, mass: 0.18, stage: 2}
  b24: {ends: [n14, n24], length: 1.0, mass: 0.18, stage: 2}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 3600.0, rest_length: 0.2939387691344, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 3600.0, rest_length: 0.2939387691344, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 3600.0, rest_length: 0.2939387691344, kind: top}
  t1_4: {route: [n14, n11], law: spring, stiffness: 3600.0, rest_length: 0.2939387691344, kind: top}
  v1_1: {route: [n11, n04], law: spring, stiffness: 3600.0, rest_length: 0.719591514827433, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 3600.0, rest_length: 0.719591514827433, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 3600.0, rest_length: 0.719591514827433, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 3600.0, rest_length: 0.719591514827433, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 3600.0, rest_length: 0.2939387691336062, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 3600.0, rest_length: 0.2939387691336062, kind: top}
  t2_3: {route: [n23, n24], law: spring, stiffness: 3600.0, rest_length: 0.2939387691336062, kind: top}
  t2_4: {route: [n24, n21], law: spring, stiffness: 3600.0, rest_length: 0.2939387691336062, kind: top}
  v2_1: {route: [n21, n14], law: spring, stiffness: 3600.0, rest_length: 0.7195915148266528, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 3600.0, rest_length: 0.7195915148266528, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 3600.0, rest_length: 0.7195915148266528, kind: vertical}
  v2_4: {route: [n24, n13], law: spring, stiffness: 3600.0, rest_length: 0.7195915148266528, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.19762441012, -0.196125544412, 0.867346936128]
    n12: [0.196125544412, -0.19762441012, 0.867346936128]
    n13: [0.19762441012, 0.196125544412, 0.867346936128]
    n14: [-0.196125544412, 0.19762441012, 0.867346936128]
    n21: [0.001308609965, 0.246998173454, 1.741456210867]
    n22: [-0.246998173454, 0.001308609965, 1.741456210867]
    n23: [-0.001308609965, -0.246998173454, 1.741456210867]
    n24: [0.246998173454, -0.001308609965, 1.741456210867]
