name: paper_p6_l2
metadata:
  source: "prismgen.model.families.prism(sides=6, stages=2, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric twist; rig actuation: stable, no bar collisions; 6-fold symmetric to 5.8e-13 m)."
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
  plate:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.225, 0.129903810568, 0.0]
      n22: [0.0, 0.259807621135, 0.0]
      n23: [-0.225, 0.129903810568, 0.0]
      n24: [-0.225, -0.129903810568, 0.0]
      n25: [0.0, -0.259807621135, 0.0]
      n26: [0.225, -0.129903810568, 0.0]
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
cables:
  a1: {route: [n02, n12, n25], law: tension, tension: 65.0, kind: active}
  a2: {route: [n03, n13, n24], law: tension, tension: 65.0, kind: active}
  a3: {route: [n04, n14, n23], law: tension, tension: 65.0, kind: active}
  a4: {route: [n05, n15, n22], law: tension, tension: 65.0, kind: active}
  a5: {route: [n06, n16, n21], law: tension, tension: 65.0, kind: active}
  a6: {route: [n01, n11, n26], law: tension, tension: 65.0, kind: active}
  p1: {route: [n03, n1b, n25], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p2: {route: [n04, n1c, n24], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p3: {route: [n05, n1d, n23], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p4: {route: [n06, n1e, n22], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p5: {route: [n01, n1f, n21], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p6: {route: [n02, n1a, n26], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  s: {route: [n11, n1f, n16, n1e, n15, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 4.204316293275222, kind: saddle}
inputs: [a1.tension, a2.tension, a3.tension, a4.tension, a5.tension, a6.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 1.443793534663
    plate.phi_z: -0.097392769504
  nodes:
    n11: [0.286720434717, 0.252059074462, 0.864767706303]
    n12: [0.361649779097, -0.122277643018, 0.864767706303]
    n13: [0.07492934438, -0.37433671748, 0.864767706303]
    n14: [-0.286720434717, -0.252059074462, 0.864767706303]
    n15: [-0.361649779097, 0.122277643018, 0.864767706303]
    n16: [-0.07492934438, 0.37433671748, 0.864767706303]
    n1e: [-0.22068673396, 0.292637078632, 0.573959540824]
    n1d: [-0.363774511165, -0.044801778572, 0.573959540824]
    n1c: [-0.143087777205, -0.337438857204, 0.573959540824]
    n1b: [0.22068673396, -0.292637078632, 0.573959540824]
    n1a: [0.363774511165, 0.044801778572, 0.573959540824]
    n1f: [0.143087777205, 0.337438857204, 0.573959540824]
