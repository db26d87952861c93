name: snelson_p3_l3
metadata:
  source: "prismgen.model.families.prism(sides=3, stages=3, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; own actuation: stable, no bar collisions; 3-fold symmetric to 3.2e-12 m)."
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
  b31: {ends: [n21, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n22, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n23, n33], length: 1.0, mass: 0.18, stage: 3}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 5400.0, rest_length: 0.36000000000000004, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 5400.0, rest_length: 0.3600000000000018, kind: top}
  t1_3: {route: [n13, n11], law: spring, stiffness: 5400.0, rest_length: 0.3600000000000018, kind: top}
  v1_1: {route: [n11, n03], law: spring, stiffness: 5400.0, rest_length: 0.700250533899621, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 5400.0, rest_length: 0.7002505338989178, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 5400.0, rest_length: 0.7002505338989178, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 5400.0, rest_length: 0.3600000000000018, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 5400.0, rest_length: 0.3600000000000018, kind: top}
  t2_3: {route: [n23, n21], law: spring, stiffness: 5400.0, rest_length: 0.36000000000000004, kind: top}
  v2_1: {route: [n21, n13], law: spring, stiffness: 5400.0, rest_length: 0.7002505338997084, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 5400.0, rest_length: 0.7002505338981273, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 5400.0, rest_length: 0.7002505338996211, kind: vertical}
  t3_1: {route: [n31, n32], law: spring, stiffness: 5400.0, rest_length: 0.3600000000000018, kind: top}
  t3_2: {route: [n32, n33], law: spring, stiffness: 5400.0, rest_length: 0.36000000000000004, kind: top}
  t3_3: {route: [n33, n31], law: spring, stiffness: 5400.0, rest_length: 0.3600000000000018, kind: top}
  v3_1: {route: [n31, n23], law: spring, stiffness: 5400.0, rest_length: 0.700250533898918, kind: vertical}
  v3_2: {route: [n32, n21], law: spring, stiffness: 5400.0, rest_length: 0.7002505338988307, kind: vertical}
  v3_3: {route: [n33, n22], law: spring, stiffness: 5400.0, rest_length: 0.7002505338997085, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.231917606874, -0.133182095651, 0.86050498519]
    n12: [0.231297881601, -0.134255491312, 0.86050498519]
    n13: [0.000619725275, 0.267437586964, 0.860504985189]
    n21: [0.134108985169, 0.230256946077, 1.717205981376]
    n22: [-0.266462857285, 0.001013314995, 1.717205981375]
    n23: [0.132353872115, -0.231270261069, 1.717205981376]
    n31: [-0.001043852866, -0.239673582191, 2.5895012347]
    n32: [0.208085337225, 0.118932787999, 2.5895012347]
    n33: [-0.207041484363, 0.120740794196, 2.5895012347]
