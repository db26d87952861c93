name: paper_p6_l1
metadata:
  source: "prismgen.model.families.prism(sides=6, stages=1, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 6-fold symmetric to 5.8e-13 m)."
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
      n11: [0.259807621135, 0.0, 0.0]
      n12: [0.129903810568, -0.225, 0.0]
      n13: [-0.129903810568, -0.225, 0.0]
      n14: [-0.259807621135, 0.0, 0.0]
      n15: [-0.129903810568, 0.225, 0.0]
      n16: [0.129903810568, 0.225, 0.0]
bars:
  b11: {ends: [n01, n12], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b12: {ends: [n02, n13], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b13: {ends: [n03, n14], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b14: {ends: [n04, n15], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b15: {ends: [n05, n16], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b16: {ends: [n06, n11], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
cables:
  a1: {route: [n01, n11], law: tension, tension: 65.0, kind: active}
  a2: {route: [n02, n12], law: tension, tension: 65.0, kind: active}
  a3: {route: [n03, n13], law: tension, tension: 65.0, kind: active}
  a4: {route: [n04, n14], law: tension, tension: 65.0, kind: active}
  a5: {route: [n05, n15], law: tension, tension: 65.0, kind: active}
  a6: {route: [n06, n16], law: tension, tension: 65.0, kind: active}
inputs: [a1.tension, a2.tension, a3.tension, a4.tension, a5.tension, a6.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 0.890161250629
    plate.phi_z: -1.091511610144
