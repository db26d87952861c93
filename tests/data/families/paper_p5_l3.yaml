name: paper_p5_l3
metadata:
  source: "prismgen.model.families.prism(sides=5, stages=3, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 5-fold symmetric to 4.9e-13 m). Prestress scaled by 1.5 (rule: docs, 'Families')."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.080284970199, -0.247091731064, 0.0]
      n03: [-0.210188780767, -0.152711088137, 0.0]
      n04: [-0.210188780767, 0.152711088137, 0.0]
      n05: [0.080284970199, 0.247091731064, 0.0]
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.210188780767, 0.152711088137, 0.0]
      n22: [-0.080284970199, 0.247091731064, 0.0]
      n23: [-0.259807621135, 0.0, 0.0]
      n24: [-0.080284970199, -0.247091731064, 0.0]
      n25: [0.210188780767, -0.152711088137, 0.0]
      n2a: [0.259807621135, 0.0, 0.0]
      n2b: [0.080284970199, -0.247091731064, 0.0]
      n2c: [-0.210188780767, -0.152711088137, 0.0]
      n2d: [-0.210188780767, 0.152711088137, 0.0]
      n2e: [0.080284970199, 0.247091731064, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n31: [0.259807621135, 0.0, 0.0]
      n32: [0.080284970199, -0.247091731064, 0.0]
      n33: [-0.210188780767, -0.152711088137, 0.0]
      n34: [-0.210188780767, 0.152711088137, 0.0]
      n35: [0.080284970199, 0.247091731064, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n04, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n05, n14], length: 1.0, mass: 0.18, stage: 1}
  b15: {ends: [n01, n15], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b24: {ends: [n24, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b25: {ends: [n25, n1e], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2a, n32], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b32: {ends: [n2b, n33], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b33: {ends: [n2c, n34], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b34: {ends: [n2d, n35], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b35: {ends: [n2e, n31], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
cables:
  a1_1: {route: [n02, n12, n24], law: tension, tension: 97.5, kind: active}
  a1_2: {route: [n03, n13, n23], law: tension, tension: 97.5, kind: active}
  a1_3: {route: [n04, n14, n22], law: tension, tension: 97.5, kind: active}
  a1_4: {route: [n05, n15, n21], law: tension, tension: 97.5, kind: active}
  a1_5: {route: [n01, n11, n25], law: tension, tension: 97.5, kind: active}
  p1_1: {route: [n03, n1b, n24], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n04, n1c, n23], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n05, n1d, n22], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n01, n1e, n21], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_5: {route: [n02, n1a, n25], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1e, n15, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 3.3687392894671357, kind: saddle}
  a3_1: {route: [n2a, n31], law: tension, tension: 97.5, kind: active}
  a3_2: {route: [n2b, n32], law: tension, tension: 97.5, kind: active}
  a3_3: {route: [n2c, n33], law: tension, tension: 97.5, kind: active}
  a3_4: {route: [n2d, n34], law: tension, tension: 97.5, kind: active}
  a3_5: {route: [n2e, n35], law: tension, tension: 97.5, kind: active}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a1_5.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension, a3_5.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.479762017221
    plate1.phi_z: -0.144800366264
    plate2.z: 2.364573409937
    plate2.phi_z: -1.112767418276
  nodes:
    n11: [0.262769913875, 0.201984583218, 0.874659767728]
    n12: [0.273299123059, -0.187492370061, 0.874659767728]
    n13: [-0.093861766729, -0.317861240548, 0.874659767728]
    n14: [-0.331308885142, -0.008956680303, 0.874659767728]
    n15: [-0.110898385063, 0.312325707694, 0.874659767728]
    n1d: [-0.249337841465, 0.207036074918, 0.606393677633]
    n1c: [-0.273952638513, -0.173156713286, 0.606393677633]
    n1b: [0.080025799557, -0.314052809109, 0.606393677633]
    n1a: [0.323411302616, -0.020938597006, 0.606393677633]
    n1e: [0.119853377805, 0.301112044483, 0.606393677633]
