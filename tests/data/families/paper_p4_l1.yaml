name: paper_p4_l1
metadata:
  source: "prismgen.model.families.prism(sides=4, stages=1, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 4-fold symmetric to 2.8e-17 m)."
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
  plate:
    kind: free
    mass: 0.86
    nodes:
      n11: [0.259807621135, 0.0, 0.0]
      n12: [0.0, -0.259807621135, 0.0]
      n13: [-0.259807621135, 0.0, 0.0]
      n14: [0.0, 0.259807621135, 0.0]
bars:
  b11: {ends: [n01, n12], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b12: {ends: [n02, n13], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b13: {ends: [n03, n14], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b14: {ends: [n04, n11], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
cables:
  a1: {route: [n01, n11], law: tension, tension: 65.0, kind: active}
  a2: {route: [n02, n12], law: tension, tension: 65.0, kind: active}
  a3: {route: [n03, n13], law: tension, tension: 65.0, kind: active}
  a4: {route: [n04, n14], law: tension, tension: 65.0, kind: active}
inputs: [a1.tension, a2.tension, a3.tension, a4.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 0.875603293228
    plate.phi_z: -0.815820264667
