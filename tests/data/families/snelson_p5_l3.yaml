name: snelson_p5_l3
metadata:
  source: "prismgen.model.families.prism(sides=5, stages=3, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; own actuation: stable, no bar collisions; 5-fold symmetric to 1.1e-12 m)."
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
  b31: {ends: [n21, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n22, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n23, n33], length: 1.0, mass: 0.18, stage: 3}
  b34: {ends: [n24, n34], length: 1.0, mass: 0.18, stage: 3}
  b35: {ends: [n25, n35], length: 1.0, mass: 0.18, stage: 3}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 5400.0, rest_length: 0.2443377410192, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 5400.0, rest_length: 0.24433774101870936, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 5400.0, rest_length: 0.24433774101834438, kind: top}
  t1_4: {route: [n14, n15], law: spring, stiffness: 5400.0, rest_length: 0.24433774101834438, kind: top}
  t1_5: {route: [n15, n11], law: spring, stiffness: 5400.0, rest_length: 0.24433774101870936, kind: top}
  v1_1: {route: [n11, n05], law: spring, stiffness: 5400.0, rest_length: 0.7337783782614472, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613648, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_5: {route: [n15, n04], law: spring, stiffness: 5400.0, rest_length: 0.7337783782614472, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 5400.0, rest_length: 0.24433774101834438, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 5400.0, rest_length: 0.24433774101834438, kind: top}
  t2_3: {route: [n23, n24], law: spring, stiffness: 5400.0, rest_length: 0.24433774101870936, kind: top}
  t2_4: {route: [n24, n25], law: spring, stiffness: 5400.0, rest_length: 0.2443377410192, kind: top}
  t2_5: {route: [n25, n21], law: spring, stiffness: 5400.0, rest_length: 0.24433774101870936, kind: top}
  v2_1: {route: [n21, n15], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613648, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613487, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 5400.0, rest_length: 0.7337783782614472, kind: vertical}
  v2_4: {route: [n24, n13], law: spring, stiffness: 5400.0, rest_length: 0.7337783782614472, kind: vertical}
  v2_5: {route: [n25, n14], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613487, kind: vertical}
  t3_1: {route: [n31, n32], law: spring, stiffness: 5400.0, rest_length: 0.24433774101870936, kind: top}
  t3_2: {route: [n32, n33], law: spring, stiffness: 5400.0, rest_length: 0.2443377410192, kind: top}
  t3_3: {route: [n33, n34], law: spring, stiffness: 5400.0, rest_length: 0.24433774101870936, kind: top}
  t3_4: {route: [n34, n35], law: spring, stiffness: 5400.0, rest_length: 0.24433774101834438, kind: top}
  t3_5: {route: [n35, n31], law: spring, stiffness: 5400.0, rest_length: 0.24433774101834438, kind: top}
  v3_1: {route: [n31, n25], law: spring, stiffness: 5400.0, rest_length: 0.7337783782614471, kind: vertical}
  v3_2: {route: [n32, n21], law: spring, stiffness: 5400.0, rest_length: 0.7337783782614471, kind: vertical}
  v3_3: {route: [n33, n22], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613485, kind: vertical}
  v3_4: {route: [n34, n23], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613646, kind: vertical}
  v3_5: {route: [n35, n24], law: spring, stiffness: 5400.0, rest_length: 0.7337783782613485, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v2_5.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length, v3_4.rest_length, v3_5.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.174764747017, -0.237697908296, 0.868703954884]
    n12: [0.172058867748, -0.23966384466, 0.868703954884]
    n13: [0.281102975351, 0.089577506421, 0.868703954884]
    n14: [0.001672325357, 0.295025788255, 0.868703954884]
    n15: [-0.28006942144, 0.092758458278, 0.868703954884]
    n21: [-0.088306578137, 0.280878054046, 1.71935309308]
    n22: [-0.294419136944, 0.002811545478, 1.71935309308]
    n23: [-0.093654455434, -0.27914042338, 1.71935309308]
    n24: [0.236537500288, -0.175329814762, 1.71935309308]
    n25: [0.239842670226, 0.170780638616, 1.71935309308]
    n31: [0.242429744449, -0.08172208638, 2.590636412722]
    n32: [0.152637233753, 0.205310874694, 2.590636412722]
    n33: [-0.148094746041, 0.2086111852, 2.590636412722]
    n34: [-0.244164820361, -0.076382071808, 2.590636412722]
    n35: [-0.0028074118, -0.255817901709, 2.590636412722]
