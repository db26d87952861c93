# Shipped by the prismgen test plugin.
name: plugin_snelson_p5
metadata:
  source: "prismgen.model.families.prism(sides=5, stages=1, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. initial_guess is a geometric guess (bar lengths exact), not an equilibrium. See docs/topology-format.md, 'Families'."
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
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 1800.0, rest_length: 0.2443377410192, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 1800.0, rest_length: 0.24433774101870936, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 1800.0, rest_length: 0.24433774101834438, kind: top}
  t1_4: {route: [n14, n15], law: spring, stiffness: 1800.0, rest_length: 0.24433774101834438, kind: top}
  t1_5: {route: [n15, n11], law: spring, stiffness: 1800.0, rest_length: 0.24433774101870936, kind: top}
  v1_1: {route: [n11, n05], law: spring, stiffness: 1800.0, rest_length: 0.7337783782614472, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 1800.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 1800.0, rest_length: 0.7337783782613648, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 1800.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_5: {route: [n15, n04], law: spring, stiffness: 1800.0, rest_length: 0.7337783782614472, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length]
initial_guess:
  nodes:
    n11: [-0.152711088137, -0.210188780767, 0.886368428443]
    n12: [0.152711088137, -0.210188780767, 0.886368428443]
    n13: [0.247091731064, 0.080284970199, 0.886368428443]
    n14: [0.0, 0.259807621135, 0.886368428443]
    n15: [-0.247091731064, 0.080284970199, 0.886368428443]
