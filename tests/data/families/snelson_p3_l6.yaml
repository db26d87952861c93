name: snelson_p3_l6
metadata:
  source: "prismgen.model.families.prism(sides=3, stages=6, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric descent; own actuation: stable, no bar collisions; 3-fold symmetric to 3.9e-12 m)."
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
  b41: {ends: [n31, n41], length: 1.0, mass: 0.18, stage: 4}
  b42: {ends: [n32, n42], length: 1.0, mass: 0.18, stage: 4}
  b43: {ends: [n33, n43], length: 1.0, mass: 0.18, stage: 4}
  b51: {ends: [n41, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n42, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n43, n53], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n51, n61], length: 1.0, mass: 0.18, stage: 6}
  b62: {ends: [n52, n62], length: 1.0, mass: 0.18, stage: 6}
  b63: {ends: [n53, n63], length: 1.0, mass: 0.18, stage: 6}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 10800.0, rest_length: 0.36000000000000004, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t1_3: {route: [n13, n11], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  v1_1: {route: [n11, n03], law: spring, stiffness: 10800.0, rest_length: 0.700250533899621, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 10800.0, rest_length: 0.7002505338989178, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 10800.0, rest_length: 0.7002505338989178, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t2_3: {route: [n23, n21], law: spring, stiffness: 10800.0, rest_length: 0.36000000000000004, kind: top}
  v2_1: {route: [n21, n13], law: spring, stiffness: 10800.0, rest_length: 0.7002505338997084, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 10800.0, rest_length: 0.7002505338981273, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 10800.0, rest_length: 0.7002505338996211, kind: vertical}
  t3_1: {route: [n31, n32], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t3_2: {route: [n32, n33], law: spring, stiffness: 10800.0, rest_length: 0.36000000000000004, kind: top}
  t3_3: {route: [n33, n31], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  v3_1: {route: [n31, n23], law: spring, stiffness: 10800.0, rest_length: 0.700250533898918, kind: vertical}
  v3_2: {route: [n32, n21], law: spring, stiffness: 10800.0, rest_length: 0.7002505338988307, kind: vertical}
  v3_3: {route: [n33, n22], law: spring, stiffness: 10800.0, rest_length: 0.7002505338997085, kind: vertical}
  t4_1: {route: [n41, n42], law: spring, stiffness: 10800.0, rest_length: 0.36000000000000004, kind: top}
  t4_2: {route: [n42, n43], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t4_3: {route: [n43, n41], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  v4_1: {route: [n41, n33], law: spring, stiffness: 10800.0, rest_length: 0.700250533899621, kind: vertical}
  v4_2: {route: [n42, n31], law: spring, stiffness: 10800.0, rest_length: 0.7002505338989176, kind: vertical}
  v4_3: {route: [n43, n32], law: spring, stiffness: 10800.0, rest_length: 0.7002505338989176, kind: vertical}
  t5_1: {route: [n51, n52], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t5_2: {route: [n52, n53], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t5_3: {route: [n53, n51], law: spring, stiffness: 10800.0, rest_length: 0.36000000000000004, kind: top}
  v5_1: {route: [n51, n43], law: spring, stiffness: 10800.0, rest_length: 0.7002505338997081, kind: vertical}
  v5_2: {route: [n52, n41], law: spring, stiffness: 10800.0, rest_length: 0.7002505338981271, kind: vertical}
  v5_3: {route: [n53, n42], law: spring, stiffness: 10800.0, rest_length: 0.700250533899621, kind: vertical}
  t6_1: {route: [n61, n62], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  t6_2: {route: [n62, n63], law: spring, stiffness: 10800.0, rest_length: 0.36000000000000004, kind: top}
  t6_3: {route: [n63, n61], law: spring, stiffness: 10800.0, rest_length: 0.3600000000000018, kind: top}
  v6_1: {route: [n61, n53], law: spring, stiffness: 10800.0, rest_length: 0.7002505338989183, kind: vertical}
  v6_2: {route: [n62, n51], law: spring, stiffness: 10800.0, rest_length: 0.7002505338988311, kind: vertical}
  v6_3: {route: [n63, n52], law: spring, stiffness: 10800.0, rest_length: 0.7002505338997089, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length, v4_1.rest_length, v4_2.rest_length, v4_3.rest_length, v5_1.rest_length, v5_2.rest_length, v5_3.rest_length, v6_1.rest_length, v6_2.rest_length, v6_3.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.232030480258, -0.133203942985, 0.860437093338]
    n12: [0.231373238639, -0.134342318863, 0.860437093337]
    n13: [0.000657241619, 0.267546261849, 0.860437093337]
    n21: [0.134905738514, 0.231236029583, 1.716323369514]
    n22: [-0.267709145145, 0.00121378188, 1.716323369514]
    n23: [0.132803406631, -0.232449811459, 1.716323369514]
    n31: [-0.001650965365, -0.267622213641, 2.572181254793]
    n32: [0.232593118311, 0.132381328877, 2.572181254793]
    n33: [-0.230942152951, 0.135240884768, 2.572181254793]
    n41: [-0.132043646451, 0.232643700802, 3.428178780236]
    n42: [-0.135453531702, -0.230675002634, 3.428178780236]
    n43: [0.267497178148, -0.001968698167, 3.428178780236]
    n51: [0.229591883736, -0.135047218887, 4.284930279146]
    n52: [0.002158380398, 0.266356013263, 4.284930279145]
    n53: [-0.231750264136, -0.131308794374, 4.284930279146]
    n61: [-0.23963344882, 0.002008043278, 5.157308317843]
    n62: [0.118077707918, -0.20853267591, 5.157308317844]
    n63: [0.121555740897, 0.206524632636, 5.157308317844]
