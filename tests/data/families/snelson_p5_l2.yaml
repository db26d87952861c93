name: snelson_p5_l2
metadata:
  source: "prismgen.model.families.prism(sides=5, stages=2, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric descent; own actuation: stable, no bar collisions; 5-fold symmetric to 7.5e-13 m)."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.080284970199, 0.247091731064, 0.0]
      n03: [-0.210188780767, 0.152711088137, 0.0]
      n04: [-0.210188780767, -0.152711088137, 0.0]
      n05: [0.080284970199, -0.247091731064, 0.0]
bars:
  b11: {ends: [n01, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n02, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n03, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n04, n14], length: 1.0, mass: 0.18, stage: 1}
  b15: {ends: [n05, n15], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n11, n21], length: 1.0, mass: 0.18, stage: 2}
  b22: {ends: [n12, n22], length: 1.0, mass: 0.18, stage: 2}
  b23: {ends: [n13, n23], length: 1.0, mass: 0.18, stage: 2}
  b24: {ends: [n14, n24], length: 1.0, mass: 0.18, stage: 2}
  b25: {ends: [n15, n25], length: 1.0, mass: 0.18, stage: 2}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 3600.0, rest_length: 0.2443377410192, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 3600.0, rest_length: 0.24433774101870936, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 3600.0, rest_length: 0.24433774101834438, kind: top}
  t1_4: {route: [n14, n15], law: spring, stiffness: 3600.0, rest_length: 0.24433774101834438, kind: top}
  t1_5: {route: [n15, n11], law: spring, stiffness: 3600.0, rest_length: 0.24433774101870936, kind: top}
  v1_1: {route: [n11, n05], law: spring, stiffness: 3600.0, rest_length: 0.7337783782614472, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 3600.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 3600.0, rest_length: 0.7337783782613648, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 3600.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_5: {route: [n15, n04], law: spring, stiffness: 3600.0, rest_length: 0.7337783782614472, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 3600.0, rest_length: 0.24433774101834438, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 3600.0, rest_length: 0.24433774101834438, kind: top}
  t2_3: {route: [n23, n24], law: spring, stiffness: 3600.0, rest_length: 0.24433774101870936, kind: top}
  t2_4: {route: [n24, n25], law: spring, stiffness: 3600.0, rest_length: 0.2443377410192, kind: top}
  t2_5: {route: [n25, n21], law: spring, stiffness: 3600.0, rest_length: 0.24433774101870936, kind: top}
  v2_1: {route: [n21, n15], law: spring, stiffness: 3600.0, rest_length: 0.7337783782613648, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 3600.0, rest_length: 0.7337783782613487, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 3600.0, rest_length: 0.7337783782614472, kind: vertical}
  v2_4: {route: [n24, n13], law: spring, stiffness: 3600.0, rest_length: 0.7337783782614472, kind: vertical}
  v2_5: {route: [n25, n14], law: spring, stiffness: 3600.0, rest_length: 0.7337783782613487, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v2_5.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.173062432948, -0.235565351782, 0.870133599695]
    n12: [0.170556729956, -0.237385851567, 0.870133599695]
    n13: [0.27847228907, 0.088852827065, 0.870133599695]
    n14: [0.001548609614, 0.292299918689, 0.870133599695]
    n15: [-0.277515195694, 0.091798457594, 0.870133599695]
    n21: [-0.07721245124, 0.243778627847, 1.742510886309]
    n22: [-0.255707212158, 0.001898333979, 1.742510886309]
    n23: [-0.080823297043, -0.242605392926, 1.742510886309]
    n24: [0.205755667502, -0.151836712662, 1.742510886309]
    n25: [0.207987292937, 0.14876514376, 1.742510886309]
