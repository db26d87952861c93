name: paper_p4_l6
metadata:
  source: "prismgen.model.families.prism(sides=4, stages=6, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 4-fold symmetric to 6.2e-17 m). Prestress scaled by 8 (rule: docs, 'Families')."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.0, -0.259807621135, 0.0]
      n03: [-0.259807621135, 0.0, 0.0]
      n04: [0.0, 0.259807621135, 0.0]
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.183711730709, 0.183711730709, 0.0]
      n22: [-0.183711730709, 0.183711730709, 0.0]
      n23: [-0.183711730709, -0.183711730709, 0.0]
      n24: [0.183711730709, -0.183711730709, 0.0]
      n2a: [0.259807621135, 0.0, 0.0]
      n2b: [0.0, -0.259807621135, 0.0]
      n2c: [-0.259807621135, 0.0, 0.0]
      n2d: [0.0, 0.259807621135, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n41: [0.183711730709, 0.183711730709, 0.0]
      n42: [-0.183711730709, 0.183711730709, 0.0]
      n43: [-0.183711730709, -0.183711730709, 0.0]
      n44: [0.183711730709, -0.183711730709, 0.0]
      n4a: [0.259807621135, 0.0, 0.0]
      n4b: [0.0, -0.259807621135, 0.0]
      n4c: [-0.259807621135, 0.0, 0.0]
      n4d: [0.0, 0.259807621135, 0.0]
  plate3:
    kind: free
    mass: 0.86
    nodes:
      n61: [0.183711730709, 0.183711730709, 0.0]
      n62: [-0.183711730709, 0.183711730709, 0.0]
      n63: [-0.183711730709, -0.183711730709, 0.0]
      n64: [0.183711730709, -0.183711730709, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n04, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n01, n14], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b24: {ends: [n24, n1d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2b, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n2c, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n2d, n33], length: 1.0, mass: 0.18, stage: 3}
  b34: {ends: [n2a, n34], length: 1.0, mass: 0.18, stage: 3}
  b41: {ends: [n41, n3c], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b42: {ends: [n42, n3b], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b43: {ends: [n43, n3a], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b44: {ends: [n44, n3d], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b51: {ends: [n4b, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n4c, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n4d, n53], length: 1.0, mass: 0.18, stage: 5}
  b54: {ends: [n4a, n54], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n61, n5c], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b62: {ends: [n62, n5b], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b63: {ends: [n63, n5a], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b64: {ends: [n64, n5d], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
cables:
  a1_1: {route: [n02, n12, n23], law: tension, tension: 520.0, kind: active}
  a1_2: {route: [n03, n13, n22], law: tension, tension: 520.0, kind: active}
  a1_3: {route: [n04, n14, n21], law: tension, tension: 520.0, kind: active}
  a1_4: {route: [n01, n11, n24], law: tension, tension: 520.0, kind: active}
  p1_1: {route: [n03, n1b, n23], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n04, n1c, n22], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n01, n1d, n21], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n02, n1a, n24], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 2.5383125434407634, kind: saddle}
  a2_1: {route: [n2b, n32, n43], law: tension, tension: 520.0, kind: active}
  a2_2: {route: [n2c, n33, n42], law: tension, tension: 520.0, kind: active}
  a2_3: {route: [n2d, n34, n41], law: tension, tension: 520.0, kind: active}
  a2_4: {route: [n2a, n31, n44], law: tension, tension: 520.0, kind: active}
  p2_1: {route: [n2c, n3b, n43], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_2: {route: [n2d, n3c, n42], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_3: {route: [n2a, n3d, n41], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_4: {route: [n2b, n3a, n44], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s2: {route: [n31, n3d, n34, n3c, n33, n3b, n32, n3a], closed: true, law: length, length: 2.538312543440501, kind: saddle}
  a3_1: {route: [n4b, n52, n63], law: tension, tension: 520.0, kind: active}
  a3_2: {route: [n4c, n53, n62], law: tension, tension: 520.0, kind: active}
  a3_3: {route: [n4d, n54, n61], law: tension, tension: 520.0, kind: active}
  a3_4: {route: [n4a, n51, n64], law: tension, tension: 520.0, kind: active}
  p3_1: {route: [n4c, n5b, n63], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_2: {route: [n4d, n5c, n62], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_3: {route: [n4a, n5d, n61], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_4: {route: [n4b, n5a, n64], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s3: {route: [n51, n5d, n54, n5c, n53, n5b, n52, n5a], closed: true, law: length, length: 2.5383125434411102, kind: saddle}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a2_1.tension, a2_2.tension, a2_3.tension, a2_4.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.542840593076
    plate1.phi_z: -0.228186701318
    plate2.z: 3.086718966594
    plate2.phi_z: -0.456927199798
    plate3.z: 4.631635725655
    plate3.phi_z: -0.686215253739
  nodes:
    n11: [0.222209189222, 0.11196649757, 0.901336275142]
    n12: [0.11196649757, -0.222209189222, 0.901336275142]
    n13: [-0.222209189222, -0.11196649757, 0.901336275142]
    n14: [-0.11196649757, 0.222209189222, 0.901336275142]
    n1c: [-0.228380578753, 0.109485649213, 0.64968836486]
    n1b: [-0.109485649213, -0.228380578753, 0.64968836486]
    n1a: [0.228380578753, -0.109485649213, 0.64968836486]
    n1d: [0.109485649213, 0.228380578753, 0.64968836486]
    n31: [0.241314878131, 0.056896369203, 2.444986477362]
    n32: [0.056896369203, -0.241314878131, 2.444986477362]
    n33: [-0.241314878131, -0.056896369203, 2.444986477362]
    n34: [-0.056896369203, 0.241314878131, 2.444986477362]
    n3c: [-0.196072617768, 0.159202224951, 2.19287265257]
    n3b: [-0.159202224951, -0.196072617768, 2.19287265257]
    n3a: [0.196072617768, -0.159202224951, 2.19287265257]
    n3d: [0.159202224951, 0.196072617768, 2.19287265257]
    n51: [0.247040655667, -0.001048097953, 3.989672111196]
    n52: [-0.001048097953, -0.247040655667, 3.989672111196]
    n53: [-0.247040655667, 0.001048097953, 3.989672111196]
    n54: [0.001048097953, 0.247040655667, 3.989672111196]
    n5c: [-0.153083340396, 0.20000970647, 3.737097242147]
    n5b: [-0.20000970647, -0.153083340396, 3.737097242147]
    n5a: [0.153083340396, -0.20000970647, 3.737097242147]
    n5d: [0.20000970647, 0.153083340396, 3.737097242147]
