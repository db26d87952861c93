name: snelson_p6_l2
metadata:
  source: "prismgen.model.families.prism(sides=6, stages=2, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric descent; own actuation: stable, no bar collisions; 6-fold symmetric to 1.3e-12 m)."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.129903810568, 0.225, 0.0]
      n03: [-0.129903810568, 0.225, 0.0]
      n04: [-0.259807621135, 0.0, 0.0]
      n05: [-0.129903810568, -0.225, 0.0]
      n06: [0.129903810568, -0.225, 0.0]
bars:
  b11: {ends: [n01, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n02, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n03, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n04, n14], length: 1.0, mass: 0.18, stage: 1}
  b15: {ends: [n05, n15], length: 1.0, mass: 0.18, stage: 1}
  b16: {ends: [n06, n16], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n11, n21], length: 1.0, mass: 0.18, stage: 2}
  b22: {ends: [n12, n22], length: 1.0, mass: 0.18, stage: 2}
  b23: {ends: [n13, n23], length: 1.0, mass: 0.18, stage: 2}
  b24: {ends: [n14, n24], length: 1.0, mass: 0.18, stage: 2}
  b25: {ends: [n15, n25], length: 1.0, mass: 0.18, stage: 2}
  b26: {ends: [n16, n26], length: 1.0, mass: 0.18, stage: 2}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 3600.0, rest_length: 0.2078460969088, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  t1_4: {route: [n14, n15], law: spring, stiffness: 3600.0, rest_length: 0.2078460969088, kind: top}
  t1_5: {route: [n15, n16], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  t1_6: {route: [n16, n11], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  v1_1: {route: [n11, n06], law: spring, stiffness: 3600.0, rest_length: 0.7440430095099972, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 3600.0, rest_length: 0.7440430095097734, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 3600.0, rest_length: 0.7440430095090053, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 3600.0, rest_length: 0.7440430095099972, kind: vertical}
  v1_5: {route: [n15, n04], law: spring, stiffness: 3600.0, rest_length: 0.7440430095097734, kind: vertical}
  v1_6: {route: [n16, n05], law: spring, stiffness: 3600.0, rest_length: 0.7440430095090053, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  t2_3: {route: [n23, n24], law: spring, stiffness: 3600.0, rest_length: 0.2078460969088, kind: top}
  t2_4: {route: [n24, n25], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  t2_5: {route: [n25, n26], law: spring, stiffness: 3600.0, rest_length: 0.207846096907999, kind: top}
  t2_6: {route: [n26, n21], law: spring, stiffness: 3600.0, rest_length: 0.2078460969088, kind: top}
  v2_1: {route: [n21, n16], law: spring, stiffness: 3600.0, rest_length: 0.7440430095105416, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 3600.0, rest_length: 0.7440430095090051, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 3600.0, rest_length: 0.744043009509229, kind: vertical}
  v2_4: {route: [n24, n13], law: spring, stiffness: 3600.0, rest_length: 0.7440430095105416, kind: vertical}
  v2_5: {route: [n25, n14], law: spring, stiffness: 3600.0, rest_length: 0.7440430095090051, kind: vertical}
  v2_6: {route: [n26, n15], law: spring, stiffness: 3600.0, rest_length: 0.744043009509229, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length, v1_6.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v2_5.rest_length, v2_6.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.155410009444, -0.265037756001, 0.870258184191]
    n12: [0.151824424937, -0.267107894181, 0.870258184191]
    n13: [0.307234434381, -0.00207013818, 0.87025818419]
    n14: [0.155410009444, 0.265037756001, 0.870258184191]
    n15: [-0.151824424937, 0.267107894181, 0.870258184191]
    n16: [-0.307234434381, 0.00207013818, 0.87025818419]
    n21: [-0.130535130062, 0.231137051078, 1.738124418812]
    n22: [-0.265438123021, 0.00252178682, 1.738124418811]
    n23: [-0.134902992959, -0.228615264258, 1.738124418811]
    n24: [0.130535130062, -0.231137051078, 1.738124418812]
    n25: [0.265438123021, -0.00252178682, 1.738124418811]
    n26: [0.134902992959, 0.228615264258, 1.738124418811]
