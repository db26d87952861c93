name: snelson_p3_l2
metadata:
  source: "prismgen.model.families.prism(sides=3, stages=2, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric descent; own actuation: stable, no bar collisions; 3-fold symmetric to 2.4e-12 m)."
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
  b21: {ends: [n11, n21], length: 1.0, mass: 0.18, stage: 2}
  b22: {ends: [n12, n22], length: 1.0, mass: 0.18, stage: 2}
  b23: {ends: [n13, n23], length: 1.0, mass: 0.18, stage: 2}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 3600.0, rest_length: 0.36000000000000004, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 3600.0, rest_length: 0.3600000000000018, kind: top}
  t1_3: {route: [n13, n11], law: spring, stiffness: 3600.0, rest_length: 0.3600000000000018, kind: top}
  v1_1: {route: [n11, n03], law: spring, stiffness: 3600.0, rest_length: 0.700250533899621, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 3600.0, rest_length: 0.7002505338989178, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 3600.0, rest_length: 0.7002505338989178, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 3600.0, rest_length: 0.3600000000000018, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 3600.0, rest_length: 0.3600000000000018, kind: top}
  t2_3: {route: [n23, n21], law: spring, stiffness: 3600.0, rest_length: 0.36000000000000004, kind: top}
  v2_1: {route: [n21, n13], law: spring, stiffness: 3600.0, rest_length: 0.7002505338997084, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 3600.0, rest_length: 0.7002505338981273, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 3600.0, rest_length: 0.7002505338996211, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.230917219771, -0.132652470064, 0.861157623611]
    n12: [0.230339018836, -0.133653943461, 0.861157623611]
    n13: [0.000578200936, 0.266306413526, 0.861157623611]
    n21: [0.120470437699, 0.20722312701, 1.733517235636]
    n22: [-0.239695711091, 0.00071889595, 1.733517235635]
    n23: [0.119225273391, -0.207942022955, 1.733517235636]
