name: paper_p4_l2
metadata:
  source: "prismgen.model.families.prism(sides=4, stages=2, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric twist; rig actuation: stable, no bar collisions; 4-fold symmetric to 5.7e-17 m)."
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
      n21: [0.183711730709, 0.183711730709, 0.0]
      n22: [-0.183711730709, 0.183711730709, 0.0]
      n23: [-0.183711730709, -0.183711730709, 0.0]
      n24: [0.183711730709, -0.183711730709, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n04, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n01, n14], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b24: {ends: [n24, n1d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
cables:
  a1: {route: [n02, n12, n23], law: tension, tension: 65.0, kind: active}
  a2: {route: [n03, n13, n22], law: tension, tension: 65.0, kind: active}
  a3: {route: [n04, n14, n21], law: tension, tension: 65.0, kind: active}
  a4: {route: [n01, n11, n24], law: tension, tension: 65.0, kind: active}
  p1: {route: [n03, n1b, n23], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p2: {route: [n04, n1c, n22], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p3: {route: [n01, n1d, n21], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p4: {route: [n02, n1a, n24], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  s: {route: [n11, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 2.5383125434407634, kind: saddle}
inputs: [a1.tension, a2.tension, a3.tension, a4.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 1.54033929209
    plate.phi_z: -0.197162914809
  nodes:
    n11: [0.221970379827, 0.120574229106, 0.897796635373]
    n12: [0.120574229106, -0.221970379827, 0.897796635373]
    n13: [-0.221970379827, -0.120574229106, 0.897796635373]
    n14: [-0.120574229106, 0.221970379827, 0.897796635373]
    n1c: [-0.231933139859, 0.102469342251, 0.64731501887]
    n1b: [-0.102469342251, -0.231933139859, 0.64731501887]
    n1a: [0.231933139859, -0.102469342251, 0.64731501887]
    n1d: [0.102469342251, 0.231933139859, 0.64731501887]
