name: paper_p12_l1
metadata:
  source: "prismgen.model.families.prism(sides=12, stages=1, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 12-fold symmetric to 5.8e-13 m)."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n0_1: [0.259807621135, 0.0, 0.0]
      n0_2: [0.225, -0.129903810568, 0.0]
      n0_3: [0.129903810568, -0.225, 0.0]
      n0_4: [0.0, -0.259807621135, 0.0]
      n0_5: [-0.129903810568, -0.225, 0.0]
      n0_6: [-0.225, -0.129903810568, 0.0]
      n0_7: [-0.259807621135, 0.0, 0.0]
      n0_8: [-0.225, 0.129903810568, 0.0]
      n0_9: [-0.129903810568, 0.225, 0.0]
      n0_10: [0.0, 0.259807621135, 0.0]
      n0_11: [0.129903810568, 0.225, 0.0]
      n0_12: [0.225, 0.129903810568, 0.0]
  plate:
    kind: free
    mass: 0.86
    nodes:
      n1_1: [0.259807621135, 0.0, 0.0]
      n1_2: [0.225, -0.129903810568, 0.0]
      n1_3: [0.129903810568, -0.225, 0.0]
      n1_4: [0.0, -0.259807621135, 0.0]
      n1_5: [-0.129903810568, -0.225, 0.0]
      n1_6: [-0.225, -0.129903810568, 0.0]
      n1_7: [-0.259807621135, 0.0, 0.0]
      n1_8: [-0.225, 0.129903810568, 0.0]
      n1_9: [-0.129903810568, 0.225, 0.0]
      n1_10: [0.0, 0.259807621135, 0.0]
      n1_11: [0.129903810568, 0.225, 0.0]
      n1_12: [0.225, 0.129903810568, 0.0]
bars:
  b1_1: {ends: [n0_1, n1_2], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_2: {ends: [n0_2, n1_3], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_3: {ends: [n0_3, n1_4], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_4: {ends: [n0_4, n1_5], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_5: {ends: [n0_5, n1_6], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_6: {ends: [n0_6, n1_7], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_7: {ends: [n0_7, n1_8], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_8: {ends: [n0_8, n1_9], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_9: {ends: [n0_9, n1_10], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_10: {ends: [n0_10, n1_11], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_11: {ends: [n0_11, n1_12], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
  b1_12: {ends: [n0_12, n1_1], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 1}
cables:
  a1: {route: [n0_1, n1_1], law: tension, tension: 65.0, kind: active}
  a2: {route: [n0_2, n1_2], law: tension, tension: 65.0, kind: active}
  a3: {route: [n0_3, n1_3], law: tension, tension: 65.0, kind: active}
  a4: {route: [n0_4, n1_4], law: tension, tension: 65.0, kind: active}
  a5: {route: [n0_5, n1_5], law: tension, tension: 65.0, kind: active}
  a6: {route: [n0_6, n1_6], law: tension, tension: 65.0, kind: active}
  a7: {route: [n0_7, n1_7], law: tension, tension: 65.0, kind: active}
  a8: {route: [n0_8, n1_8], law: tension, tension: 65.0, kind: active}
  a9: {route: [n0_9, n1_9], law: tension, tension: 65.0, kind: active}
  a10: {route: [n0_10, n1_10], law: tension, tension: 65.0, kind: active}
  a11: {route: [n0_11, n1_11], law: tension, tension: 65.0, kind: active}
  a12: {route: [n0_12, n1_12], law: tension, tension: 65.0, kind: active}
inputs: [a1.tension, a2.tension, a3.tension, a4.tension, a5.tension, a6.tension, a7.tension, a8.tension, a9.tension, a10.tension, a11.tension, a12.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 0.905633091789
    plate.phi_z: -1.385688944386
