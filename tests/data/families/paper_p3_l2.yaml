name: paper_p3_l2
metadata:
  source: "prismgen.model.families.prism(sides=3, stages=2, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 3-fold symmetric to 5.8e-13 m)."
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
  plate:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.129903810568, 0.225, 0.0]
      n22: [-0.259807621135, 0.0, 0.0]
      n23: [0.129903810568, -0.225, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n01, n13], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
cables:
  a1: {route: [n02, n12, n22], law: tension, tension: 65.0, kind: active}
  a2: {route: [n03, n13, n21], law: tension, tension: 65.0, kind: active}
  a3: {route: [n01, n11, n23], law: tension, tension: 65.0, kind: active}
  p1: {route: [n03, n1b, n22], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p2: {route: [n01, n1c, n21], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p3: {route: [n02, n1a, n23], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  s: {route: [n11, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 1.7676113266623361, kind: saddle}
inputs: [a1.tension, a2.tension, a3.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 1.594390847904
    plate.phi_z: -0.380664005036
  nodes:
    n11: [0.164855397895, 0.033832679865, 0.919849255509]
    n12: [-0.053127738706, -0.15968530246, 0.919849255509]
    n13: [-0.111727659189, 0.125852622595, 0.919849255509]
    n1b: [-0.184356118044, 0.00988871295, 0.685380111809]
    n1a: [0.083614182396, -0.164601438044, 0.685380111809]
    n1c: [0.100741935648, 0.154712725094, 0.685380111809]
