name: paper_p6_l3
metadata:
  source: "prismgen.model.families.prism(sides=6, stages=3, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 6-fold symmetric to 5.8e-13 m). Prestress scaled by 1.5 (rule: docs, 'Families')."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.129903810568, -0.225, 0.0]
      n03: [-0.129903810568, -0.225, 0.0]
      n04: [-0.259807621135, 0.0, 0.0]
      n05: [-0.129903810568, 0.225, 0.0]
      n06: [0.129903810568, 0.225, 0.0]
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.225, 0.129903810568, 0.0]
      n22: [0.0, 0.259807621135, 0.0]
      n23: [-0.225, 0.129903810568, 0.0]
      n24: [-0.225, -0.129903810568, 0.0]
      n25: [0.0, -0.259807621135, 0.0]
      n26: [0.225, -0.129903810568, 0.0]
      n2a: [0.259807621135, 0.0, 0.0]
      n2b: [0.129903810568, -0.225, 0.0]
      n2c: [-0.129903810568, -0.225, 0.0]
      n2d: [-0.259807621135, 0.0, 0.0]
      n2e: [-0.129903810568, 0.225, 0.0]
      n2f: [0.129903810568, 0.225, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n31: [0.259807621135, 0.0, 0.0]
      n32: [0.129903810568, -0.225, 0.0]
      n33: [-0.129903810568, -0.225, 0.0]
      n34: [-0.259807621135, 0.0, 0.0]
      n35: [-0.129903810568, 0.225, 0.0]
      n36: [0.129903810568, 0.225, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n04, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n05, n14], length: 1.0, mass: 0.18, stage: 1}
  b15: {ends: [n06, n15], length: 1.0, mass: 0.18, stage: 1}
  b16: {ends: [n01, n16], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1e], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b24: {ends: [n24, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b25: {ends: [n25, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b26: {ends: [n26, n1f], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2a, n32], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b32: {ends: [n2b, n33], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b33: {ends: [n2c, n34], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b34: {ends: [n2d, n35], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b35: {ends: [n2e, n36], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b36: {ends: [n2f, n31], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
cables:
  a1_1: {route: [n02, n12, n25], law: tension, tension: 97.5, kind: active}
  a1_2: {route: [n03, n13, n24], law: tension, tension: 97.5, kind: active}
  a1_3: {route: [n04, n14, n23], law: tension, tension: 97.5, kind: active}
  a1_4: {route: [n05, n15, n22], law: tension, tension: 97.5, kind: active}
  a1_5: {route: [n06, n16, n21], law: tension, tension: 97.5, kind: active}
  a1_6: {route: [n01, n11, n26], law: tension, tension: 97.5, kind: active}
  p1_1: {route: [n03, n1b, n25], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n04, n1c, n24], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n05, n1d, n23], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n06, n1e, n22], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_5: {route: [n01, n1f, n21], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  p1_6: {route: [n02, n1a, n26], law: tension, tension: 135.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1f, n16, n1e, n15, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 4.204316293275222, kind: saddle}
  a3_1: {route: [n2a, n31], law: tension, tension: 97.5, kind: active}
  a3_2: {route: [n2b, n32], law: tension, tension: 97.5, kind: active}
  a3_3: {route: [n2c, n33], law: tension, tension: 97.5, kind: active}
  a3_4: {route: [n2d, n34], law: tension, tension: 97.5, kind: active}
  a3_5: {route: [n2e, n35], law: tension, tension: 97.5, kind: active}
  a3_6: {route: [n2f, n36], law: tension, tension: 97.5, kind: active}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a1_5.tension, a1_6.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension, a3_5.tension, a3_6.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.435344798719
    plate1.phi_z: -0.113063740812
    plate2.z: 2.326439207456
    plate2.phi_z: -1.19003708056
  nodes:
    n11: [0.289534725392, 0.25909240475, 0.860332792991]
    n12: [0.369147967137, -0.121198225092, 0.860332792991]
    n13: [0.079613241745, -0.380290629842, 0.860332792991]
    n14: [-0.289534725392, -0.25909240475, 0.860332792991]
    n15: [-0.369147967137, 0.121198225092, 0.860332792991]
    n16: [-0.079613241745, 0.380290629842, 0.860332792991]
    n1e: [-0.228046332099, 0.296749385164, 0.572023358183]
    n1d: [-0.371015672159, -0.049119224255, 0.572023358183]
    n1c: [-0.14296934006, -0.34586860942, 0.572023358183]
    n1b: [0.228046332099, -0.296749385164, 0.572023358183]
    n1a: [0.371015672159, 0.049119224255, 0.572023358183]
    n1f: [0.14296934006, 0.34586860942, 0.572023358183]
