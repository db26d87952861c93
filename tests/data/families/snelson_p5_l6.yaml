name: snelson_p5_l6
metadata:
  source: "prismgen.model.families.prism(sides=5, stages=6, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; own actuation: stable, no bar collisions; 5-fold symmetric to 1.8e-12 m)."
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
  b41: {ends: [n31, n41], length: 1.0, mass: 0.18, stage: 4}
  b42: {ends: [n32, n42], length: 1.0, mass: 0.18, stage: 4}
  b43: {ends: [n33, n43], length: 1.0, mass: 0.18, stage: 4}
  b44: {ends: [n34, n44], length: 1.0, mass: 0.18, stage: 4}
  b45: {ends: [n35, n45], length: 1.0, mass: 0.18, stage: 4}
  b51: {ends: [n41, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n42, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n43, n53], length: 1.0, mass: 0.18, stage: 5}
  b54: {ends: [n44, n54], length: 1.0, mass: 0.18, stage: 5}
  b55: {ends: [n45, n55], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n51, n61], length: 1.0, mass: 0.18, stage: 6}
  b62: {ends: [n52, n62], length: 1.0, mass: 0.18, stage: 6}
  b63: {ends: [n53, n63], length: 1.0, mass: 0.18, stage: 6}
  b64: {ends: [n54, n64], length: 1.0, mass: 0.18, stage: 6}
  b65: {ends: [n55, n65], length: 1.0, mass: 0.18, stage: 6}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 10800.0, rest_length: 0.2443377410192, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t1_4: {route: [n14, n15], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t1_5: {route: [n15, n11], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  v1_1: {route: [n11, n05], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614472, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613648, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613487, kind: vertical}
  v1_5: {route: [n15, n04], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614472, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t2_3: {route: [n23, n24], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t2_4: {route: [n24, n25], law: spring, stiffness: 10800.0, rest_length: 0.2443377410192, kind: top}
  t2_5: {route: [n25, n21], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  v2_1: {route: [n21, n15], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613648, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613487, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614472, kind: vertical}
  v2_4: {route: [n24, n13], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614472, kind: vertical}
  v2_5: {route: [n25, n14], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613487, kind: vertical}
  t3_1: {route: [n31, n32], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t3_2: {route: [n32, n33], law: spring, stiffness: 10800.0, rest_length: 0.2443377410192, kind: top}
  t3_3: {route: [n33, n34], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t3_4: {route: [n34, n35], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t3_5: {route: [n35, n31], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  v3_1: {route: [n31, n25], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614471, kind: vertical}
  v3_2: {route: [n32, n21], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614471, kind: vertical}
  v3_3: {route: [n33, n22], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613485, kind: vertical}
  v3_4: {route: [n34, n23], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613646, kind: vertical}
  v3_5: {route: [n35, n24], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613485, kind: vertical}
  t4_1: {route: [n41, n42], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t4_2: {route: [n42, n43], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t4_3: {route: [n43, n44], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t4_4: {route: [n44, n45], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t4_5: {route: [n45, n41], law: spring, stiffness: 10800.0, rest_length: 0.2443377410192, kind: top}
  v4_1: {route: [n41, n35], law: spring, stiffness: 10800.0, rest_length: 0.733778378261349, kind: vertical}
  v4_2: {route: [n42, n31], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613649, kind: vertical}
  v4_3: {route: [n43, n32], law: spring, stiffness: 10800.0, rest_length: 0.733778378261349, kind: vertical}
  v4_4: {route: [n44, n33], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614474, kind: vertical}
  v4_5: {route: [n45, n34], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614474, kind: vertical}
  t5_1: {route: [n51, n52], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t5_2: {route: [n52, n53], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t5_3: {route: [n53, n54], law: spring, stiffness: 10800.0, rest_length: 0.2443377410192, kind: top}
  t5_4: {route: [n54, n55], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t5_5: {route: [n55, n51], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  v5_1: {route: [n51, n45], law: spring, stiffness: 10800.0, rest_length: 0.733778378261349, kind: vertical}
  v5_2: {route: [n52, n41], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614474, kind: vertical}
  v5_3: {route: [n53, n42], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614474, kind: vertical}
  v5_4: {route: [n54, n43], law: spring, stiffness: 10800.0, rest_length: 0.733778378261349, kind: vertical}
  v5_5: {route: [n55, n44], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613649, kind: vertical}
  t6_1: {route: [n61, n62], law: spring, stiffness: 10800.0, rest_length: 0.2443377410192, kind: top}
  t6_2: {route: [n62, n63], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  t6_3: {route: [n63, n64], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t6_4: {route: [n64, n65], law: spring, stiffness: 10800.0, rest_length: 0.24433774101834438, kind: top}
  t6_5: {route: [n65, n61], law: spring, stiffness: 10800.0, rest_length: 0.24433774101870936, kind: top}
  v6_1: {route: [n61, n55], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614467, kind: vertical}
  v6_2: {route: [n62, n51], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613482, kind: vertical}
  v6_3: {route: [n63, n52], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613644, kind: vertical}
  v6_4: {route: [n64, n53], law: spring, stiffness: 10800.0, rest_length: 0.7337783782613482, kind: vertical}
  v6_5: {route: [n65, n54], law: spring, stiffness: 10800.0, rest_length: 0.7337783782614467, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v2_5.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length, v3_4.rest_length, v3_5.rest_length, v4_1.rest_length, v4_2.rest_length, v4_3.rest_length, v4_4.rest_length, v4_5.rest_length, v5_1.rest_length, v5_2.rest_length, v5_3.rest_length, v5_4.rest_length, v5_5.rest_length, v6_1.rest_length, v6_2.rest_length, v6_3.rest_length, v6_4.rest_length, v6_5.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.175022922775, -0.237878208963, 0.868525391559]
    n12: [0.172150563176, -0.239965100367, 0.868525391559]
    n13: [0.281417822, 0.089571620822, 0.868525391559]
    n14: [0.00177521586, 0.295323406462, 0.868525391559]
    n15: [-0.280320678262, 0.092948282045, 0.868525391559]
    n21: [-0.088647644299, 0.283858777083, 1.717247860132]
    n22: [-0.297359368252, 0.003408266356, 1.717247860132]
    n23: [-0.095130552155, -0.281752352633, 1.717247860132]
    n24: [0.238565453652, -0.177540796694, 1.717247860132]
    n25: [0.242572111053, 0.172026105886, 1.717247860132]
    n31: [0.281257198447, -0.096316196835, 2.564972695512]
    n32: [0.178515400734, 0.237728149682, 2.564972695512]
    n33: [-0.170928613278, 0.24324027342, 2.564972695512]
    n34: [-0.28415509339, -0.087397393277, 2.564972695512]
    n35: [-0.004688892513, -0.297254832994, 2.564972695512]
    n41: [-0.24352072626, -0.169986571038, 3.413017980685]
    n42: [0.08641479317, -0.284130712829, 3.413017980685]
    n43: [0.29692800557, -0.00561586674, 3.413017980685]
    n44: [0.097096806484, 0.280659916306, 3.413017980686]
    n45: [-0.236918878964, 0.179073234296, 3.413017980686]
    n51: [0.00614021712, 0.294263451887, 4.262806971885]
    n52: [-0.277963741987, 0.096772100959, 4.262806971885]
    n53: [-0.177931257309, -0.234455004333, 4.262806971885]
    n54: [0.167996177309, -0.241673262472, 4.262806971885]
    n55: [0.281758604865, 0.085092713952, 4.262806971885]
    n61: [0.203629145584, -0.154765805773, 5.13422584298]
    n62: [0.210115894614, 0.145837561683, 5.13422584298]
    n63: [-0.073770381136, 0.244898375727, 5.13422584298]
    n64: [-0.25570849752, 0.005517958305, 5.13422584298]
    n65: [-0.084266161543, -0.241488089949, 5.13422584298]
