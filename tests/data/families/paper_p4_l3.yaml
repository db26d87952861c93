name: paper_p4_l3
metadata:
  source: "prismgen.model.families.prism(sides=4, stages=3, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 4-fold symmetric to 6.2e-17 m). Prestress scaled by 1.5 (rule: docs, 'Families')."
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
      n31: [0.259807621135, 0.0, 0.0]
      n32: [0.0, -0.259807621135, 0.0]
      n33: [-0.259807621135, 0.0, 0.0]
      n34: [0.0, 0.259807621135, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n04, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n01, n14], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b24: {ends: [n24, n1d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2a, n32], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b32: {ends: [n2b, n33], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b33: {ends: [n2c, n34], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b34: {ends: [n2d, n31], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
cables:
  a1_1: {route: [n02, n12, n23], law: tension, tension: 97.5, kind: active}
  a1_2: {route: [n03, n13, n22], law: tension, tension: 97.5, kind: active}
  a1_3: {route: [n04, n14, n21], law: tension, tension: 97.5, kind: active}
  a1_4: {route: [n01, n11, n24], law: tension, tension: 97.5, kind: active}
  p1_1: {route: [n03, n1b, n23], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n04, n1c, n22], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n01, n1d, n21], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n02, n1a, n24], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 2.5383125434407634, kind: saddle}
  a3_1: {route: [n2a, n31], law: tension, tension: 97.5, kind: active}
  a3_2: {route: [n2b, n32], law: tension, tension: 97.5, kind: active}
  a3_3: {route: [n2c, n33], law: tension, tension: 97.5, kind: active}
  a3_4: {route: [n2d, n34], law: tension, tension: 97.5, kind: active}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.538708445814
    plate1.phi_z: -0.20780755186
    plate2.z: 2.414839560645
    plate2.phi_z: -1.013685721555
  nodes:
    n11: [0.222020540608, 0.122130775404, 0.897123146952]
    n12: [0.122130775404, -0.222020540608, 0.897123146952]
    n13: [-0.222020540608, -0.122130775404, 0.897123146952]
    n14: [-0.122130775404, 0.222020540608, 0.897123146952]
    n1c: [-0.233959029431, 0.102031538206, 0.64738774864]
    n1b: [-0.102031538206, -0.233959029431, 0.64738774864]
    n1a: [0.233959029431, -0.102031538206, 0.64738774864]
    n1d: [0.102031538206, 0.233959029431, 0.64738774864]
