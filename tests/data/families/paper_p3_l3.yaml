name: paper_p3_l3
metadata:
  source: "prismgen.model.families.prism(sides=3, stages=3, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 3-fold symmetric to 5.8e-13 m). Prestress scaled by 2 (rule: docs, 'Families')."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [-0.129903810568, -0.225, 0.0]
      n03: [-0.129903810568, 0.225, 0.0]
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.129903810568, 0.225, 0.0]
      n22: [-0.259807621135, 0.0, 0.0]
      n23: [0.129903810568, -0.225, 0.0]
      n2a: [0.259807621135, 0.0, 0.0]
      n2b: [-0.129903810568, -0.225, 0.0]
      n2c: [-0.129903810568, 0.225, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n31: [0.259807621135, 0.0, 0.0]
      n32: [-0.129903810568, -0.225, 0.0]
      n33: [-0.129903810568, 0.225, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n01, n13], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2a, n32], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b32: {ends: [n2b, n33], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b33: {ends: [n2c, n31], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
cables:
  a1_1: {route: [n02, n12, n22], law: tension, tension: 130.0, kind: active}
  a1_2: {route: [n03, n13, n21], law: tension, tension: 130.0, kind: active}
  a1_3: {route: [n01, n11, n23], law: tension, tension: 130.0, kind: active}
  p1_1: {route: [n03, n1b, n22], law: tension, tension: 180.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n01, n1c, n21], law: tension, tension: 180.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n02, n1a, n23], law: tension, tension: 180.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 1.7676113266623361, kind: saddle}
  a3_1: {route: [n2a, n31], law: tension, tension: 130.0, kind: active}
  a3_2: {route: [n2b, n32], law: tension, tension: 130.0, kind: active}
  a3_3: {route: [n2c, n33], law: tension, tension: 130.0, kind: active}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a3_1.tension, a3_2.tension, a3_3.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.594456371188
    plate1.phi_z: -0.395411130702
    plate2.z: 2.458977110525
    plate2.phi_z: -0.929331412359
  nodes:
    n11: [0.164218609287, 0.032631543528, 0.920390129194]
    n12: [-0.053849558984, -0.158533259181, 0.920390129194]
    n13: [-0.110369050303, 0.125901715653, 0.920390129194]
    n1b: [-0.184941819552, 0.011465048369, 0.685951899504]
    n1a: [0.082541886633, -0.165896838138, 0.685951899504]
    n1c: [0.102399932919, 0.154431789769, 0.685951899504]
