name: snelson_p4_l6
metadata:
  source: "prismgen.model.families.prism(sides=4, stages=6, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; own actuation: stable, no bar collisions; 4-fold symmetric to 6.9e-17 m)."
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
  b31: {ends: [n21, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n22, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n23, n33], length: 1.0, mass: 0.18, stage: 3}
  b34: {ends: [n24, n34], length: 1.0, mass: 0.18, stage: 3}
  b41: {ends: [n31, n41], length: 1.0, mass: 0.18, stage: 4}
  b42: {ends: [n32, n42], length: 1.0, mass: 0.18, stage: 4}
  b43: {ends: [n33, n43], length: 1.0, mass: 0.18, stage: 4}
  b44: {ends: [n34, n44], length: 1.0, mass: 0.18, stage: 4}
  b51: {ends: [n41, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n42, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n43, n53], length: 1.0, mass: 0.18, stage: 5}
  b54: {ends: [n44, n54], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n51, n61], length: 1.0, mass: 0.18, stage: 6}
  b62: {ends: [n52, n62], length: 1.0, mass: 0.18, stage: 6}
  b63: {ends: [n53, n63], length: 1.0, mass: 0.18, stage: 6}
  b64: {ends: [n54, n64], length: 1.0, mass: 0.18, stage: 6}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t1_4: {route: [n14, n11], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  v1_1: {route: [n11, n04], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t2_3: {route: [n23, n24], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t2_4: {route: [n24, n21], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  v2_1: {route: [n21, n14], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266528, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266528, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266528, kind: vertical}
  v2_4: {route: [n24, n13], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266528, kind: vertical}
  t3_1: {route: [n31, n32], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t3_2: {route: [n32, n33], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t3_3: {route: [n33, n34], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t3_4: {route: [n34, n31], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  v3_1: {route: [n31, n24], law: spring, stiffness: 10800.0, rest_length: 0.7195915148274328, kind: vertical}
  v3_2: {route: [n32, n21], law: spring, stiffness: 10800.0, rest_length: 0.7195915148274328, kind: vertical}
  v3_3: {route: [n33, n22], law: spring, stiffness: 10800.0, rest_length: 0.7195915148274328, kind: vertical}
  v3_4: {route: [n34, n23], law: spring, stiffness: 10800.0, rest_length: 0.7195915148274328, kind: vertical}
  t4_1: {route: [n41, n42], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t4_2: {route: [n42, n43], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t4_3: {route: [n43, n44], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t4_4: {route: [n44, n41], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  v4_1: {route: [n41, n34], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
  v4_2: {route: [n42, n31], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
  v4_3: {route: [n43, n32], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
  v4_4: {route: [n44, n33], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
  t5_1: {route: [n51, n52], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t5_2: {route: [n52, n53], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t5_3: {route: [n53, n54], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  t5_4: {route: [n54, n51], law: spring, stiffness: 10800.0, rest_length: 0.2939387691344, kind: top}
  v5_1: {route: [n51, n44], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  v5_2: {route: [n52, n41], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  v5_3: {route: [n53, n42], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  v5_4: {route: [n54, n43], law: spring, stiffness: 10800.0, rest_length: 0.719591514827433, kind: vertical}
  t6_1: {route: [n61, n62], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t6_2: {route: [n62, n63], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t6_3: {route: [n63, n64], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  t6_4: {route: [n64, n61], law: spring, stiffness: 10800.0, rest_length: 0.2939387691336062, kind: top}
  v6_1: {route: [n61, n54], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
  v6_2: {route: [n62, n51], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
  v6_3: {route: [n63, n52], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
  v6_4: {route: [n64, n53], law: spring, stiffness: 10800.0, rest_length: 0.7195915148266531, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length, v3_4.rest_length, v4_1.rest_length, v4_2.rest_length, v4_3.rest_length, v4_4.rest_length, v5_1.rest_length, v5_2.rest_length, v5_3.rest_length, v5_4.rest_length, v6_1.rest_length, v6_2.rest_length, v6_3.rest_length, v6_4.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.199147681205, -0.197437373612, 0.866243911353]
    n12: [0.197437373612, -0.199147681205, 0.866243911353]
    n13: [0.199147681205, 0.197437373612, 0.866243911353]
    n14: [-0.197437373612, 0.199147681205, 0.866243911353]
    n21: [0.002275365422, 0.281280513685, 1.720795220912]
    n22: [-0.281280513685, 0.002275365422, 1.720795220912]
    n23: [-0.002275365422, -0.281280513685, 1.720795220912]
    n24: [0.281280513685, -0.002275365422, 1.720795220912]
    n31: [0.196621202489, -0.201022253501, 2.574969521848]
    n32: [0.201022253501, 0.196621202489, 2.574969521848]
    n33: [-0.196621202489, 0.201022253501, 2.574969521848]
    n34: [-0.201022253501, -0.196621202489, 2.574969521848]
    n41: [-0.280968532132, 0.003719045816, 3.429363485859]
    n42: [-0.003719045816, -0.280968532132, 3.429363485859]
    n43: [0.280968532132, -0.003719045816, 3.429363485859]
    n44: [0.003719045816, 0.280968532132, 3.429363485859]
    n51: [0.200273974238, 0.194514524063, 4.284935069973]
    n52: [-0.194514524063, 0.200273974238, 4.284935069973]
    n53: [-0.200273974238, -0.194514524063, 4.284935069973]
    n54: [0.194514524063, -0.200273974238, 4.284935069973]
    n61: [-0.003725687875, -0.246942797276, 5.158719695206]
    n62: [0.246942797276, -0.003725687875, 5.158719695206]
    n63: [0.003725687875, 0.246942797276, 5.158719695206]
    n64: [-0.246942797276, 0.003725687875, 5.158719695206]
