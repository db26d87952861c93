name: snelson_p12_l6
metadata:
  source: "prismgen.model.families.prism(sides=12, stages=6, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric descent; own actuation: stable, no bar collisions; 12-fold symmetric to 6.9e-13 m)."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n0_1: [0.259807621135, 0.0, 0.0]
      n0_2: [0.225, 0.129903810568, 0.0]
      n0_3: [0.129903810568, 0.225, 0.0]
      n0_4: [0.0, 0.259807621135, 0.0]
      n0_5: [-0.129903810568, 0.225, 0.0]
      n0_6: [-0.225, 0.129903810568, 0.0]
      n0_7: [-0.259807621135, 0.0, 0.0]
      n0_8: [-0.225, -0.129903810568, 0.0]
      n0_9: [-0.129903810568, -0.225, 0.0]
      n0_10: [0.0, -0.259807621135, 0.0]
      n0_11: [0.129903810568, -0.225, 0.0]
      n0_12: [0.225, -0.129903810568, 0.0]
bars:
  b1_1: {ends: [n0_1, n1_1], length: 1.0, mass: 0.18, stage: 1}
  b1_2: {ends: [n0_2, n1_2], length: 1.0, mass: 0.18, stage: 1}
  b1_3: {ends: [n0_3, n1_3], length: 1.0, mass: 0.18, stage: 1}
  b1_4: {ends: [n0_4, n1_4], length: 1.0, mass: 0.18, stage: 1}
  b1_5: {ends: [n0_5, n1_5], length: 1.0, mass: 0.18, stage: 1}
  b1_6: {ends: [n0_6, n1_6], length: 1.0, mass: 0.18, stage: 1}
  b1_7: {ends: [n0_7, n1_7], length: 1.0, mass: 0.18, stage: 1}
  b1_8: {ends: [n0_8, n1_8], length: 1.0, mass: 0.18, stage: 1}
  b1_9: {ends: [n0_9, n1_9], length: 1.0, mass: 0.18, stage: 1}
  b1_10: {ends: [n0_10, n1_10], length: 1.0, mass: 0.18, stage: 1}
  b1_11: {ends: [n0_11, n1_11], length: 1.0, mass: 0.18, stage: 1}
  b1_12: {ends: [n0_12, n1_12], length: 1.0, mass: 0.18, stage: 1}
  b2_1: {ends: [n1_1, n2_1], length: 1.0, mass: 0.18, stage: 2}
  b2_2: {ends: [n1_2, n2_2], length: 1.0, mass: 0.18, stage: 2}
  b2_3: {ends: [n1_3, n2_3], length: 1.0, mass: 0.18, stage: 2}
  b2_4: {ends: [n1_4, n2_4], length: 1.0, mass: 0.18, stage: 2}
  b2_5: {ends: [n1_5, n2_5], length: 1.0, mass: 0.18, stage: 2}
  b2_6: {ends: [n1_6, n2_6], length: 1.0, mass: 0.18, stage: 2}
  b2_7: {ends: [n1_7, n2_7], length: 1.0, mass: 0.18, stage: 2}
  b2_8: {ends: [n1_8, n2_8], length: 1.0, mass: 0.18, stage: 2}
  b2_9: {ends: [n1_9, n2_9], length: 1.0, mass: 0.18, stage: 2}
  b2_10: {ends: [n1_10, n2_10], length: 1.0, mass: 0.18, stage: 2}
  b2_11: {ends: [n1_11, n2_11], length: 1.0, mass: 0.18, stage: 2}
  b2_12: {ends: [n1_12, n2_12], length: 1.0, mass: 0.18, stage: 2}
  b3_1: {ends: [n2_1, n3_1], length: 1.0, mass: 0.18, stage: 3}
  b3_2: {ends: [n2_2, n3_2], length: 1.0, mass: 0.18, stage: 3}
  b3_3: {ends: [n2_3, n3_3], length: 1.0, mass: 0.18, stage: 3}
  b3_4: {ends: [n2_4, n3_4], length: 1.0, mass: 0.18, stage: 3}
  b3_5: {ends: [n2_5, n3_5], length: 1.0, mass: 0.18, stage: 3}
  b3_6: {ends: [n2_6, n3_6], length: 1.0, mass: 0.18, stage: 3}
  b3_7: {ends: [n2_7, n3_7], length: 1.0, mass: 0.18, stage: 3}
  b3_8: {ends: [n2_8, n3_8], length: 1.0, mass: 0.18, stage: 3}
  b3_9: {ends: [n2_9, n3_9], length: 1.0, mass: 0.18, stage: 3}
  b3_10: {ends: [n2_10, n3_10], length: 1.0, mass: 0.18, stage: 3}
  b3_11: {ends: [n2_11, n3_11], length: 1.0, mass: 0.18, stage: 3}
  b3_12: {ends: [n2_12, n3_12], length: 1.0, mass: 0.18, stage: 3}
  b4_1: {ends: [n3_1, n4_1], length: 1.0, mass: 0.18, stage: 4}
  b4_2: {ends: [n3_2, n4_2], length: 1.0, mass: 0.18, stage: 4}
  b4_3: {ends: [n3_3, n4_3], length: 1.0, mass: 0.18, stage: 4}
  b4_4: {ends: [n3_4, n4_4], length: 1.0, mass: 0.18, stage: 4}
  b4_5: {ends: [n3_5, n4_5], length: 1.0, mass: 0.18, stage: 4}
  b4_6: {ends: [n3_6, n4_6], length: 1.0, mass: 0.18, stage: 4}
  b4_7: {ends: [n3_7, n4_7], length: 1.0, mass: 0.18, stage: 4}
  b4_8: {ends: [n3_8, n4_8], length: 1.0, mass: 0.18, stage: 4}
  b4_9: {ends: [n3_9, n4_9], length: 1.0, mass: 0.18, stage: 4}
  b4_10: {ends: [n3_10, n4_10], length: 1.0, mass: 0.18, stage: 4}
  b4_11: {ends: [n3_11, n4_11], length: 1.0, mass: 0.18, stage: 4}
  b4_12: {ends: [n3_12, n4_12], length: 1.0, mass: 0.18, stage: 4}
  b5_1: {ends: [n4_1, n5_1], length: 1.0, mass: 0.18, stage: 5}
  b5_2: {ends: [n4_2, n5_2], length: 1.0, mass: 0.18, stage: 5}
  b5_3: {ends: [n4_3, n5_3], length: 1.0, mass: 0.18, stage: 5}
  b5_4: {ends: [n4_4, n5_4], length: 1.0, mass: 0.18, stage: 5}
  b5_5: {ends: [n4_5, n5_5], length: 1.0, mass: 0.18, stage: 5}
  b5_6: {ends: [n4_6, n5_6], length: 1.0, mass: 0.18, stage: 5}
  b5_7: {ends: [n4_7, n5_7], length: 1.0, mass: 0.18, stage: 5}
  b5_8: {ends: [n4_8, n5_8], length: 1.0, mass: 0.18, stage: 5}
  b5_9: {ends: [n4_9, n5_9], length: 1.0, mass: 0.18, stage: 5}
  b5_10: {ends: [n4_10, n5_10], length: 1.0, mass: 0.18, stage: 5}
  b5_11: {ends: [n4_11, n5_11], length: 1.0, mass: 0.18, stage: 5}
  b5_12: {ends: [n4_12, n5_12], length: 1.0, mass: 0.18, stage: 5}
  b6_1: {ends: [n5_1, n6_1], length: 1.0, mass: 0.18, stage: 6}
  b6_2: {ends: [n5_2, n6_2], length: 1.0, mass: 0.18, stage: 6}
  b6_3: {ends: [n5_3, n6_3], length: 1.0, mass: 0.18, stage: 6}
  b6_4: {ends: [n5_4, n6_4], length: 1.0, mass: 0.18, stage: 6}
  b6_5: {ends: [n5_5, n6_5], length: 1.0, mass: 0.18, stage: 6}
  b6_6: {ends: [n5_6, n6_6], length: 1.0, mass: 0.18, stage: 6}
  b6_7: {ends: [n5_7, n6_7], length: 1.0, mass: 0.18, stage: 6}
  b6_8: {ends: [n5_8, n6_8], length: 1.0, mass: 0.18, stage: 6}
  b6_9: {ends: [n5_9, n6_9], length: 1.0, mass: 0.18, stage: 6}
  b6_10: {ends: [n5_10, n6_10], length: 1.0, mass: 0.18, stage: 6}
  b6_11: {ends: [n5_11, n6_11], length: 1.0, mass: 0.18, stage: 6}
  b6_12: {ends: [n5_12, n6_12], length: 1.0, mass: 0.18, stage: 6}
cables:
  t1_1: {route: [n1_1, n1_2], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t1_2: {route: [n1_2, n1_3], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t1_3: {route: [n1_3, n1_4], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t1_4: {route: [n1_4, n1_5], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t1_5: {route: [n1_5, n1_6], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t1_6: {route: [n1_6, n1_7], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t1_7: {route: [n1_7, n1_8], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t1_8: {route: [n1_8, n1_9], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t1_9: {route: [n1_9, n1_10], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t1_10: {route: [n1_10, n1_11], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t1_11: {route: [n1_11, n1_12], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t1_12: {route: [n1_12, n1_1], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  v1_1: {route: [n1_1, n0_12], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_2: {route: [n1_2, n0_1], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_3: {route: [n1_3, n0_2], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  v1_4: {route: [n1_4, n0_3], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_5: {route: [n1_5, n0_4], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_6: {route: [n1_6, n0_5], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  v1_7: {route: [n1_7, n0_6], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_8: {route: [n1_8, n0_7], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_9: {route: [n1_9, n0_8], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  v1_10: {route: [n1_10, n0_9], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_11: {route: [n1_11, n0_10], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_12: {route: [n1_12, n0_11], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  t2_1: {route: [n2_1, n2_2], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_2: {route: [n2_2, n2_3], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_3: {route: [n2_3, n2_4], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t2_4: {route: [n2_4, n2_5], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_5: {route: [n2_5, n2_6], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_6: {route: [n2_6, n2_7], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t2_7: {route: [n2_7, n2_8], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_8: {route: [n2_8, n2_9], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_9: {route: [n2_9, n2_10], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t2_10: {route: [n2_10, n2_11], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_11: {route: [n2_11, n2_12], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t2_12: {route: [n2_12, n2_1], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  v2_1: {route: [n2_1, n1_12], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_2: {route: [n2_2, n1_1], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_3: {route: [n2_3, n1_2], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  v2_4: {route: [n2_4, n1_3], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_5: {route: [n2_5, n1_4], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_6: {route: [n2_6, n1_5], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  v2_7: {route: [n2_7, n1_6], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_8: {route: [n2_8, n1_7], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_9: {route: [n2_9, n1_8], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  v2_10: {route: [n2_10, n1_9], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_11: {route: [n2_11, n1_10], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_12: {route: [n2_12, n1_11], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325754, kind: vertical}
  t3_1: {route: [n3_1, n3_2], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t3_2: {route: [n3_2, n3_3], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t3_3: {route: [n3_3, n3_4], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t3_4: {route: [n3_4, n3_5], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t3_5: {route: [n3_5, n3_6], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t3_6: {route: [n3_6, n3_7], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t3_7: {route: [n3_7, n3_8], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t3_8: {route: [n3_8, n3_9], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t3_9: {route: [n3_9, n3_10], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t3_10: {route: [n3_10, n3_11], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t3_11: {route: [n3_11, n3_12], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t3_12: {route: [n3_12, n3_1], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  v3_1: {route: [n3_1, n2_12], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_2: {route: [n3_2, n2_1], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_3: {route: [n3_3, n2_2], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323597, kind: vertical}
  v3_4: {route: [n3_4, n2_3], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_5: {route: [n3_5, n2_4], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_6: {route: [n3_6, n2_5], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323597, kind: vertical}
  v3_7: {route: [n3_7, n2_6], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_8: {route: [n3_8, n2_7], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_9: {route: [n3_9, n2_8], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323597, kind: vertical}
  v3_10: {route: [n3_10, n2_9], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_11: {route: [n3_11, n2_10], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_12: {route: [n3_12, n2_11], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323597, kind: vertical}
  t4_1: {route: [n4_1, n4_2], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t4_2: {route: [n4_2, n4_3], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t4_3: {route: [n4_3, n4_4], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t4_4: {route: [n4_4, n4_5], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t4_5: {route: [n4_5, n4_6], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t4_6: {route: [n4_6, n4_7], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t4_7: {route: [n4_7, n4_8], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t4_8: {route: [n4_8, n4_9], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t4_9: {route: [n4_9, n4_10], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t4_10: {route: [n4_10, n4_11], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t4_11: {route: [n4_11, n4_12], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t4_12: {route: [n4_12, n4_1], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  v4_1: {route: [n4_1, n3_12], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  v4_2: {route: [n4_2, n3_1], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v4_3: {route: [n4_3, n3_2], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  v4_4: {route: [n4_4, n3_3], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  v4_5: {route: [n4_5, n3_4], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v4_6: {route: [n4_6, n3_5], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  v4_7: {route: [n4_7, n3_6], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  v4_8: {route: [n4_8, n3_7], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v4_9: {route: [n4_9, n3_8], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  v4_10: {route: [n4_10, n3_9], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  v4_11: {route: [n4_11, n3_10], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v4_12: {route: [n4_12, n3_11], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  t5_1: {route: [n5_1, n5_2], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_2: {route: [n5_2, n5_3], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_3: {route: [n5_3, n5_4], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t5_4: {route: [n5_4, n5_5], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_5: {route: [n5_5, n5_6], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_6: {route: [n5_6, n5_7], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t5_7: {route: [n5_7, n5_8], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_8: {route: [n5_8, n5_9], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_9: {route: [n5_9, n5_10], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  t5_10: {route: [n5_10, n5_11], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_11: {route: [n5_11, n5_12], law: spring, stiffness: 10800.0, rest_length: 0.10758905665983175, kind: top}
  t5_12: {route: [n5_12, n5_1], law: spring, stiffness: 10800.0, rest_length: 0.10758905666080001, kind: top}
  v5_1: {route: [n5_1, n4_12], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  v5_2: {route: [n5_2, n4_1], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v5_3: {route: [n5_3, n4_2], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  v5_4: {route: [n5_4, n4_3], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  v5_5: {route: [n5_5, n4_4], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v5_6: {route: [n5_6, n4_5], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  v5_7: {route: [n5_7, n4_6], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  v5_8: {route: [n5_8, n4_7], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v5_9: {route: [n5_9, n4_8], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  v5_10: {route: [n5_10, n4_9], law: spring, stiffness: 10800.0, rest_length: 0.77154135923236, kind: vertical}
  v5_11: {route: [n5_11, n4_10], law: spring, stiffness: 10800.0, rest_length: 0.7715413592326935, kind: vertical}
  v5_12: {route: [n5_12, n4_11], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325756, kind: vertical}
  t6_1: {route: [n6_1, n6_2], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t6_2: {route: [n6_2, n6_3], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t6_3: {route: [n6_3, n6_4], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t6_4: {route: [n6_4, n6_5], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t6_5: {route: [n6_5, n6_6], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t6_6: {route: [n6_6, n6_7], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t6_7: {route: [n6_7, n6_8], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t6_8: {route: [n6_8, n6_9], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t6_9: {route: [n6_9, n6_10], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t6_10: {route: [n6_10, n6_11], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  t6_11: {route: [n6_11, n6_12], law: spring, stiffness: 10800.0, rest_length: 0.10758905665978834, kind: top}
  t6_12: {route: [n6_12, n6_1], law: spring, stiffness: 10800.0, rest_length: 0.10758905666035601, kind: top}
  v6_1: {route: [n6_1, n5_12], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323593, kind: vertical}
  v6_2: {route: [n6_2, n5_1], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325748, kind: vertical}
  v6_3: {route: [n6_3, n5_2], law: spring, stiffness: 10800.0, rest_length: 0.771541359232693, kind: vertical}
  v6_4: {route: [n6_4, n5_3], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323593, kind: vertical}
  v6_5: {route: [n6_5, n5_4], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325748, kind: vertical}
  v6_6: {route: [n6_6, n5_5], law: spring, stiffness: 10800.0, rest_length: 0.771541359232693, kind: vertical}
  v6_7: {route: [n6_7, n5_6], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323593, kind: vertical}
  v6_8: {route: [n6_8, n5_7], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325748, kind: vertical}
  v6_9: {route: [n6_9, n5_8], law: spring, stiffness: 10800.0, rest_length: 0.771541359232693, kind: vertical}
  v6_10: {route: [n6_10, n5_9], law: spring, stiffness: 10800.0, rest_length: 0.7715413592323593, kind: vertical}
  v6_11: {route: [n6_11, n5_10], law: spring, stiffness: 10800.0, rest_length: 0.7715413592325748, kind: vertical}
  v6_12: {route: [n6_12, n5_11], law: spring, stiffness: 10800.0, rest_length: 0.771541359232693, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length, v1_6.rest_length, v1_7.rest_length, v1_8.rest_length, v1_9.rest_length, v1_10.rest_length, v1_11.rest_length, v1_12.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v2_5.rest_length, v2_6.rest_length, v2_7.rest_length, v2_8.rest_length, v2_9.rest_length, v2_10.rest_length, v2_11.rest_length, v2_12.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length, v3_4.rest_length, v3_5.rest_length, v3_6.rest_length, v3_7.rest_length, v3_8.rest_length, v3_9.rest_length, v3_10.rest_length, v3_11.rest_length, v3_12.rest_length, v4_1.rest_length, v4_2.rest_length, v4_3.rest_length, v4_4.rest_length, v4_5.rest_length, v4_6.rest_length, v4_7.rest_length, v4_8.rest_length, v4_9.rest_length, v4_10.rest_length, v4_11.rest_length, v4_12.rest_length, v5_1.rest_length, v5_2.rest_length, v5_3.rest_length, v5_4.rest_length, v5_5.rest_length, v5_6.rest_length, v5_7.rest_length, v5_8.rest_length, v5_9.rest_length, v5_10.rest_length, v5_11.rest_length, v5_12.rest_length, v6_1.rest_length, v6_2.rest_length, v6_3.rest_length, v6_4.rest_length, v6_5.rest_length, v6_6.rest_length, v6_7.rest_length, v6_8.rest_length, v6_9.rest_length, v6_10.rest_length, v6_11.rest_length, v6_12.rest_length]
actuation: rig
initial_guess:
  nodes:
    n1_1: [-0.117307142051, -0.408413495194, 0.831253795378]
    n1_2: [0.102615782536, -0.412350033112, 0.831253795378]
    n1_3: [0.295042891061, -0.305797712659, 0.831253795378]
    n1_4: [0.408413495194, -0.117307142051, 0.831253795378]
    n1_5: [0.412350033112, 0.102615782536, 0.831253795378]
    n1_6: [0.305797712659, 0.295042891061, 0.831253795378]
    n1_7: [0.117307142051, 0.408413495194, 0.831253795378]
    n1_8: [-0.102615782536, 0.412350033112, 0.831253795378]
    n1_9: [-0.295042891061, 0.305797712659, 0.831253795378]
    n1_10: [-0.408413495194, 0.117307142051, 0.831253795378]
    n1_11: [-0.412350033112, -0.102615782536, 0.831253795378]
    n1_12: [-0.305797712659, -0.295042891061, 0.831253795378]
    n2_1: [-0.375926071449, 0.237509386106, 1.549515503093]
    n2_2: [-0.444316220873, 0.017726126281, 1.549515503093]
    n2_3: [-0.39365219773, -0.206806834767, 1.549515503093]
    n2_4: [-0.237509386106, -0.375926071449, 1.549515503093]
    n2_5: [-0.017726126281, -0.444316220873, 1.549515503093]
    n2_6: [0.206806834767, -0.39365219773, 1.549515503093]
    n2_7: [0.375926071449, -0.237509386106, 1.549515503093]
    n2_8: [0.444316220873, -0.017726126281, 1.549515503093]
    n2_9: [0.39365219773, 0.206806834767, 1.549515503093]
    n2_10: [0.237509386106, 0.375926071449, 1.549515503093]
    n2_11: [0.017726126281, 0.444316220873, 1.549515503093]
    n2_12: [-0.206806834767, 0.39365219773, 1.549515503093]
    n3_1: [0.331965694129, 0.295437134212, 2.253456995141]
    n3_2: [0.139772157195, 0.421838910513, 2.253456995141]
    n3_3: [-0.089873216385, 0.435209291406, 2.253456995141]
    n3_4: [-0.295437134212, 0.331965694129, 2.253456995141]
    n3_5: [-0.421838910513, 0.139772157195, 2.253456995141]
    n3_6: [-0.435209291406, -0.089873216385, 2.253456995141]
    n3_7: [-0.331965694129, -0.295437134212, 2.253456995141]
    n3_8: [-0.139772157195, -0.421838910513, 2.253456995141]
    n3_9: [0.089873216385, -0.435209291406, 2.253456995141]
    n3_10: [0.295437134212, -0.331965694129, 2.253456995141]
    n3_11: [0.421838910513, -0.139772157195, 2.253456995141]
    n3_12: [0.435209291406, 0.089873216385, 2.253456995141]
    n4_1: [0.193547309489, -0.398428459618, 2.960132938196]
    n4_2: [0.36683111666, -0.248275512876, 2.960132938196]
    n4_3: [0.441822822364, -0.031597342958, 2.960132938196]
    n4_4: [0.398428459618, 0.193547309489, 2.960132938196]
    n4_5: [0.248275512876, 0.36683111666, 2.960132938196]
    n4_6: [0.031597342958, 0.441822822364, 2.960132938196]
    n4_7: [-0.193547309489, 0.398428459618, 2.960132938196]
    n4_8: [-0.36683111666, 0.248275512876, 2.960132938196]
    n4_9: [-0.441822822364, 0.031597342958, 2.960132938196]
    n4_10: [-0.398428459618, -0.193547309489, 2.960132938196]
    n4_11: [-0.248275512876, -0.36683111666, 2.960132938196]
    n4_12: [-0.031597342958, -0.441822822364, 2.960132938196]
    n5_1: [-0.42704589865, -0.078748708899, 3.676141965368]
    n5_2: [-0.330458242364, -0.281721331746, 3.676141965368]
    n5_3: [-0.145324566904, -0.409206951262, 3.676141965368]
    n5_4: [0.078748708899, -0.42704589865, 3.676141965368]
    n5_5: [0.281721331746, -0.330458242364, 3.676141965368]
    n5_6: [0.409206951262, -0.145324566904, 3.676141965368]
    n5_7: [0.42704589865, 0.078748708899, 3.676141965368]
    n5_8: [0.330458242364, 0.281721331746, 3.676141965368]
    n5_9: [0.145324566904, 0.409206951262, 3.676141965368]
    n5_10: [-0.078748708899, 0.42704589865, 3.676141965368]
    n5_11: [-0.281721331746, 0.330458242364, 3.676141965368]
    n5_12: [-0.409206951262, 0.145324566904, 3.676141965368]
    n6_1: [0.028115066195, 0.342135208247, 4.460798083913]
    n6_2: [-0.14671924257, 0.310355314968, 4.460798083913]
    n6_3: [-0.282240248773, 0.195415965677, 4.460798083913]
    n6_4: [-0.342135208247, 0.028115066195, 4.460798083913]
    n6_5: [-0.310355314968, -0.14671924257, 4.460798083913]
    n6_6: [-0.195415965677, -0.282240248773, 4.460798083913]
    n6_7: [-0.028115066195, -0.342135208247, 4.460798083913]
    n6_8: [0.14671924257, -0.310355314968, 4.460798083913]
    n6_9: [0.282240248773, -0.195415965677, 4.460798083913]
    n6_10: [0.342135208247, -0.028115066195, 4.460798083913]
    n6_11: [0.310355314968, 0.14671924257, 4.460798083913]
    n6_12: [0.195415965677, 0.282240248773, 4.460798083913]
