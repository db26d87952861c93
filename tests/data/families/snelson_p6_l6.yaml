name: snelson_p6_l6
metadata:
  source: "prismgen.model.families.prism(sides=6, stages=6, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric descent; own actuation: stable, no bar collisions; 6-fold symmetric to 1.3e-12 m)."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.129903810568, 0.225, 0.0]
      n03: [-0.129903810568, 0.225, 0.0]
      n04: [-0.259807621135, 0.0, 0.0]
      n05: [-0.129903810568, -0.225, 0.0]
      n06: [0.129903810568, -0.225, 0.0]
bars:
  b11: {ends: [n01, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n02, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n03, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n04, n14], length: 1.0, mass: 0.18, stage: 1}
  b15: {ends: [n05, n15], length: 1.0, mass: 0.18, stage: 1}
  b16: {ends: [n06, n16], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n11, n21], length: 1.0, mass: 0.18, stage: 2}
  b22: {ends: [n12, n22], length: 1.0, mass: 0.18, stage: 2}
  b23: {ends: [n13, n23], length: 1.0, mass: 0.18, stage: 2}
  b24: {ends: [n14, n24], length: 1.0, mass: 0.18, stage: 2}
  b25: {ends: [n15, n25], length: 1.0, mass: 0.18, stage: 2}
  b26: {ends: [n16, n26], length: 1.0, mass: 0.18, stage: 2}
  b31: {ends: [n21, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n22, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n23, n33], length: 1.0, mass: 0.18, stage: 3}
  b34: {ends: [n24, n34], length: 1.0, mass: 0.18, stage: 3}
  b35: {ends: [n25, n35], length: 1.0, mass: 0.18, stage: 3}
  b36: {ends: [n26, n36], length: 1.0, mass: 0.18, stage: 3}
  b41: {ends: [n31, n41], length: 1.0, mass: 0.18, stage: 4}
  b42: {ends: [n32, n42], length: 1.0, mass: 0.18, stage: 4}
  b43: {ends: [n33, n43], length: 1.0, mass: 0.18, stage: 4}
  b44: {ends: [n34, n44], length: 1.0, mass: 0.18, stage: 4}
  b45: {ends: [n35, n45], length: 1.0, mass: 0.18, stage: 4}
  b46: {ends: [n36, n46], length: 1.0, mass: 0.18, stage: 4}
  b51: {ends: [n41, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n42, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n43, n53], length: 1.0, mass: 0.18, stage: 5}
  b54: {ends: [n44, n54], length: 1.0, mass: 0.18, stage: 5}
  b55: {ends: [n45, n55], length: 1.0, mass: 0.18, stage: 5}
  b56: {ends: [n46, n56], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n51, n61], length: 1.0, mass: 0.18, stage: 6}
  b62: {ends: [n52, n62], length: 1.0, mass: 0.18, stage: 6}
  b63: {ends: [n53, n63], length: 1.0, mass: 0.18, stage: 6}
  b64: {ends: [n54, n64], length: 1.0, mass: 0.18, stage: 6}
  b65: {ends: [n55, n65], length: 1.0, mass: 0.18, stage: 6}
  b66: {ends: [n56, n66], length: 1.0, mass: 0.18, stage: 6}
cables:
  t1_1: {route: [n11, n12], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t1_2: {route: [n12, n13], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t1_3: {route: [n13, n14], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t1_4: {route: [n14, n15], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t1_5: {route: [n15, n16], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t1_6: {route: [n16, n11], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  v1_1: {route: [n11, n06], law: spring, stiffness: 10800.0, rest_length: 0.7440430095099972, kind: vertical}
  v1_2: {route: [n12, n01], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  v1_3: {route: [n13, n02], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090053, kind: vertical}
  v1_4: {route: [n14, n03], law: spring, stiffness: 10800.0, rest_length: 0.7440430095099972, kind: vertical}
  v1_5: {route: [n15, n04], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  v1_6: {route: [n16, n05], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090053, kind: vertical}
  t2_1: {route: [n21, n22], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t2_2: {route: [n22, n23], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t2_3: {route: [n23, n24], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t2_4: {route: [n24, n25], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t2_5: {route: [n25, n26], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t2_6: {route: [n26, n21], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  v2_1: {route: [n21, n16], law: spring, stiffness: 10800.0, rest_length: 0.7440430095105416, kind: vertical}
  v2_2: {route: [n22, n11], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090051, kind: vertical}
  v2_3: {route: [n23, n12], law: spring, stiffness: 10800.0, rest_length: 0.744043009509229, kind: vertical}
  v2_4: {route: [n24, n13], law: spring, stiffness: 10800.0, rest_length: 0.7440430095105416, kind: vertical}
  v2_5: {route: [n25, n14], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090051, kind: vertical}
  v2_6: {route: [n26, n15], law: spring, stiffness: 10800.0, rest_length: 0.744043009509229, kind: vertical}
  t3_1: {route: [n31, n32], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t3_2: {route: [n32, n33], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t3_3: {route: [n33, n34], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t3_4: {route: [n34, n35], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t3_5: {route: [n35, n36], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t3_6: {route: [n36, n31], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  v3_1: {route: [n31, n26], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  v3_2: {route: [n32, n21], law: spring, stiffness: 10800.0, rest_length: 0.744043009509229, kind: vertical}
  v3_3: {route: [n33, n22], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  v3_4: {route: [n34, n23], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  v3_5: {route: [n35, n24], law: spring, stiffness: 10800.0, rest_length: 0.744043009509229, kind: vertical}
  v3_6: {route: [n36, n25], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  t4_1: {route: [n41, n42], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t4_2: {route: [n42, n43], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t4_3: {route: [n43, n44], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t4_4: {route: [n44, n45], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t4_5: {route: [n45, n46], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t4_6: {route: [n46, n41], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  v4_1: {route: [n41, n36], law: spring, stiffness: 10800.0, rest_length: 0.7440430095099971, kind: vertical}
  v4_2: {route: [n42, n31], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  v4_3: {route: [n43, n32], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090051, kind: vertical}
  v4_4: {route: [n44, n33], law: spring, stiffness: 10800.0, rest_length: 0.7440430095099971, kind: vertical}
  v4_5: {route: [n45, n34], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097734, kind: vertical}
  v4_6: {route: [n46, n35], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090051, kind: vertical}
  t5_1: {route: [n51, n52], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t5_2: {route: [n52, n53], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t5_3: {route: [n53, n54], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t5_4: {route: [n54, n55], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t5_5: {route: [n55, n56], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t5_6: {route: [n56, n51], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  v5_1: {route: [n51, n46], law: spring, stiffness: 10800.0, rest_length: 0.7440430095105416, kind: vertical}
  v5_2: {route: [n52, n41], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090051, kind: vertical}
  v5_3: {route: [n53, n42], law: spring, stiffness: 10800.0, rest_length: 0.7440430095092289, kind: vertical}
  v5_4: {route: [n54, n43], law: spring, stiffness: 10800.0, rest_length: 0.7440430095105416, kind: vertical}
  v5_5: {route: [n55, n44], law: spring, stiffness: 10800.0, rest_length: 0.7440430095090051, kind: vertical}
  v5_6: {route: [n56, n45], law: spring, stiffness: 10800.0, rest_length: 0.7440430095092289, kind: vertical}
  t6_1: {route: [n61, n62], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t6_2: {route: [n62, n63], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t6_3: {route: [n63, n64], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t6_4: {route: [n64, n65], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  t6_5: {route: [n65, n66], law: spring, stiffness: 10800.0, rest_length: 0.2078460969088, kind: top}
  t6_6: {route: [n66, n61], law: spring, stiffness: 10800.0, rest_length: 0.207846096907999, kind: top}
  v6_1: {route: [n61, n56], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097736, kind: vertical}
  v6_2: {route: [n62, n51], law: spring, stiffness: 10800.0, rest_length: 0.7440430095092292, kind: vertical}
  v6_3: {route: [n63, n52], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097736, kind: vertical}
  v6_4: {route: [n64, n53], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097736, kind: vertical}
  v6_5: {route: [n65, n54], law: spring, stiffness: 10800.0, rest_length: 0.7440430095092292, kind: vertical}
  v6_6: {route: [n66, n55], law: spring, stiffness: 10800.0, rest_length: 0.7440430095097736, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length, v1_6.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v2_5.rest_length, v2_6.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length, v3_4.rest_length, v3_5.rest_length, v3_6.rest_length, v4_1.rest_length, v4_2.rest_length, v4_3.rest_length, v4_4.rest_length, v4_5.rest_length, v4_6.rest_length, v5_1.rest_length, v5_2.rest_length, v5_3.rest_length, v5_4.rest_length, v5_5.rest_length, v5_6.rest_length, v6_1.rest_length, v6_2.rest_length, v6_3.rest_length, v6_4.rest_length, v6_5.rest_length, v6_6.rest_length]
actuation: rig
initial_guess:
  nodes:
    n11: [-0.157809420253, -0.268563750925, 0.868026219899]
    n12: [0.153678320711, -0.270948842358, 0.868026219899]
    n13: [0.311487740963, -0.002385091433, 0.868026219898]
    n14: [0.157809420253, 0.268563750925, 0.868026219899]
    n15: [-0.153678320711, 0.270948842358, 0.868026219899]
    n16: [-0.311487740963, 0.002385091433, 0.868026219898]
    n21: [-0.153534205489, 0.275288629724, 1.707196232829]
    n22: [-0.315174049459, 0.004679792559, 1.707196232828]
    n23: [-0.16163984397, -0.270608837165, 1.707196232828]
    n24: [0.153534205489, -0.275288629724, 1.707196232829]
    n25: [0.315174049459, -0.004679792559, 1.707196232828]
    n26: [0.16163984397, 0.270608837165, 1.707196232828]
    n31: [0.315088173316, -0.006478657681, 2.544453816749]
    n32: [0.163154768791, 0.269635033682, 2.544453816749]
    n33: [-0.151933404524, 0.276113691363, 2.544453816749]
    n34: [-0.315088173316, 0.006478657681, 2.544453816749]
    n35: [-0.163154768791, -0.269635033682, 2.544453816749]
    n36: [0.151933404524, -0.276113691363, 2.544453816749]
    n41: [-0.164040480792, -0.268572209089, 3.382154660203]
    n42: [0.150570115427, -0.276349328159, 3.382154660203]
    n43: [0.314610596218, -0.00777711907, 3.382154660202]
    n44: [0.164040480792, 0.268572209089, 3.382154660203]
    n45: [-0.150570115427, 0.276349328159, 3.382154660203]
    n46: [-0.314610596218, 0.00777711907, 3.382154660202]
    n51: [-0.148131151534, 0.273549927693, 4.222303743433]
    n52: [-0.310966762353, 0.008489623527, 4.222303743433]
    n53: [-0.162835610819, -0.265060304166, 4.222303743432]
    n54: [0.148131151534, -0.273549927693, 4.222303743433]
    n55: [0.310966762353, -0.008489623527, 4.222303743433]
    n56: [0.162835610819, 0.265060304166, 4.222303743432]
    n61: [0.265565371085, -0.007497049566, 5.088252808763]
    n62: [0.13927532092, 0.226237832941, 5.088252808763]
    n63: [-0.126290050166, 0.233734882507, 5.088252808763]
    n64: [-0.265565371085, 0.007497049566, 5.088252808763]
    n65: [-0.13927532092, -0.226237832941, 5.088252808763]
    n66: [0.126290050166, -0.233734882507, 5.088252808763]
