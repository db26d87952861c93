name: paper_p5_l2
metadata:
  source: "prismgen.model.families.prism(sides=5, stages=2, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric twist; rig actuation: stable, no bar collisions; 5-fold symmetric to 4.9e-13 m)."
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
  plate:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.210188780767, 0.152711088137, 0.0]
      n22: [-0.080284970199, 0.247091731064, 0.0]
      n23: [-0.259807621135, 0.0, 0.0]
      n24: [-0.080284970199, -0.247091731064, 0.0]
      n25: [0.210188780767, -0.152711088137, 0.0]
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
cables:
  a1: {route: [n02, n12, n24], law: tension, tension: 65.0, kind: active}
  a2: {route: [n03, n13, n23], law: tension, tension: 65.0, kind: active}
  a3: {route: [n04, n14, n22], law: tension, tension: 65.0, kind: active}
  a4: {route: [n05, n15, n21], law: tension, tension: 65.0, kind: active}
  a5: {route: [n01, n11, n25], law: tension, tension: 65.0, kind: active}
  p1: {route: [n03, n1b, n24], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p2: {route: [n04, n1c, n23], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p3: {route: [n05, n1d, n22], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p4: {route: [n01, n1e, n21], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p5: {route: [n02, n1a, n25], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  s: {route: [n11, n1e, n15, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 3.3687392894671357, kind: saddle}
inputs: [a1.tension, a2.tension, a3.tension, a4.tension, a5.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 1.484024224688
    plate.phi_z: -0.131754734249
  nodes:
    n11: [0.261700482113, 0.198196769621, 0.876816151308]
    n12: [0.269366225666, -0.187645778788, 0.876816151308]
    n13: [-0.09522299923, -0.314168238757, 0.876816151308]
    n14: [-0.3282172757, -0.00652087095, 0.876816151308]
    n15: [-0.107626432848, 0.310138118874, 0.876816151308]
    n1d: [-0.244683857257, 0.206119207763, 0.606879286233]
    n1c: [-0.271642485819, -0.169013838811, 0.606879286233]
    n1b: [0.076799568233, -0.310575504718, 0.606879286233]
    n1a: [0.319107229308, -0.022932379178, 0.606879286233]
    n1e: [0.120419545535, 0.296402514943, 0.606879286233]
