name: snelson_p12_l3
metadata:
  source: "prismgen.model.families.prism(sides=12, stages=3, pattern='snelson', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; own actuation: stable, no bar collisions; 12-fold symmetric to 6.7e-13 m)."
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
cables:
  t1_1: {route: [n1_1, n1_2], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t1_2: {route: [n1_2, n1_3], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t1_3: {route: [n1_3, n1_4], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t1_4: {route: [n1_4, n1_5], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t1_5: {route: [n1_5, n1_6], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t1_6: {route: [n1_6, n1_7], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t1_7: {route: [n1_7, n1_8], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t1_8: {route: [n1_8, n1_9], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t1_9: {route: [n1_9, n1_10], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t1_10: {route: [n1_10, n1_11], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t1_11: {route: [n1_11, n1_12], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t1_12: {route: [n1_12, n1_1], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  v1_1: {route: [n1_1, n0_12], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_2: {route: [n1_2, n0_1], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_3: {route: [n1_3, n0_2], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  v1_4: {route: [n1_4, n0_3], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_5: {route: [n1_5, n0_4], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_6: {route: [n1_6, n0_5], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  v1_7: {route: [n1_7, n0_6], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_8: {route: [n1_8, n0_7], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_9: {route: [n1_9, n0_8], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  v1_10: {route: [n1_10, n0_9], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  v1_11: {route: [n1_11, n0_10], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v1_12: {route: [n1_12, n0_11], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  t2_1: {route: [n2_1, n2_2], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_2: {route: [n2_2, n2_3], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_3: {route: [n2_3, n2_4], law: spring, stiffness: 5400.0, rest_length: 0.10758905665978834, kind: top}
  t2_4: {route: [n2_4, n2_5], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_5: {route: [n2_5, n2_6], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_6: {route: [n2_6, n2_7], law: spring, stiffness: 5400.0, rest_length: 0.10758905665978834, kind: top}
  t2_7: {route: [n2_7, n2_8], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_8: {route: [n2_8, n2_9], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_9: {route: [n2_9, n2_10], law: spring, stiffness: 5400.0, rest_length: 0.10758905665978834, kind: top}
  t2_10: {route: [n2_10, n2_11], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_11: {route: [n2_11, n2_12], law: spring, stiffness: 5400.0, rest_length: 0.10758905666035601, kind: top}
  t2_12: {route: [n2_12, n2_1], law: spring, stiffness: 5400.0, rest_length: 0.10758905665978834, kind: top}
  v2_1: {route: [n2_1, n1_12], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_2: {route: [n2_2, n1_1], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_3: {route: [n2_3, n1_2], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  v2_4: {route: [n2_4, n1_3], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_5: {route: [n2_5, n1_4], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_6: {route: [n2_6, n1_5], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  v2_7: {route: [n2_7, n1_6], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_8: {route: [n2_8, n1_7], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_9: {route: [n2_9, n1_8], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  v2_10: {route: [n2_10, n1_9], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326934, kind: vertical}
  v2_11: {route: [n2_11, n1_10], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323599, kind: vertical}
  v2_12: {route: [n2_12, n1_11], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325754, kind: vertical}
  t3_1: {route: [n3_1, n3_2], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t3_2: {route: [n3_2, n3_3], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t3_3: {route: [n3_3, n3_4], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t3_4: {route: [n3_4, n3_5], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t3_5: {route: [n3_5, n3_6], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t3_6: {route: [n3_6, n3_7], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t3_7: {route: [n3_7, n3_8], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t3_8: {route: [n3_8, n3_9], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t3_9: {route: [n3_9, n3_10], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t3_10: {route: [n3_10, n3_11], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  t3_11: {route: [n3_11, n3_12], law: spring, stiffness: 5400.0, rest_length: 0.10758905666080001, kind: top}
  t3_12: {route: [n3_12, n3_1], law: spring, stiffness: 5400.0, rest_length: 0.10758905665983175, kind: top}
  v3_1: {route: [n3_1, n2_12], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_2: {route: [n3_2, n2_1], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_3: {route: [n3_3, n2_2], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323597, kind: vertical}
  v3_4: {route: [n3_4, n2_3], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_5: {route: [n3_5, n2_4], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_6: {route: [n3_6, n2_5], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323597, kind: vertical}
  v3_7: {route: [n3_7, n2_6], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_8: {route: [n3_8, n2_7], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_9: {route: [n3_9, n2_8], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323597, kind: vertical}
  v3_10: {route: [n3_10, n2_9], law: spring, stiffness: 5400.0, rest_length: 0.7715413592326932, kind: vertical}
  v3_11: {route: [n3_11, n2_10], law: spring, stiffness: 5400.0, rest_length: 0.7715413592325753, kind: vertical}
  v3_12: {route: [n3_12, n2_11], law: spring, stiffness: 5400.0, rest_length: 0.7715413592323597, kind: vertical}
inputs: [v1_1.rest_length, v1_2.rest_length, v1_3.rest_length, v1_4.rest_length, v1_5.rest_length, v1_6.rest_length, v1_7.rest_length, v1_8.rest_length, v1_9.rest_length, v1_10.rest_length, v1_11.rest_length, v1_12.rest_length, v2_1.rest_length, v2_2.rest_length, v2_3.rest_length, v2_4.rest_length, v2_5.rest_length, v2_6.rest_length, v2_7.rest_length, v2_8.rest_length, v2_9.rest_length, v2_10.rest_length, v2_11.rest_length, v2_12.rest_length, v3_1.rest_length, v3_2.rest_length, v3_3.rest_length, v3_4.rest_length, v3_5.rest_length, v3_6.rest_length, v3_7.rest_length, v3_8.rest_length, v3_9.rest_length, v3_10.rest_length, v3_11.rest_length, v3_12.rest_length]
actuation: rig
initial_guess:
  nodes:
    n1_1: [-0.116450543102, -0.407037923373, 0.832315999354]
    n1_2: [0.102669833076, -0.410730453495, 0.832315999354]
    n1_3: [0.294279910394, -0.304368090297, 0.832315999354]
    n1_4: [0.407037923373, -0.116450543102, 0.832315999354]
    n1_5: [0.410730453495, 0.102669833076, 0.832315999354]
    n1_6: [0.304368090297, 0.294279910394, 0.832315999354]
    n1_7: [0.116450543102, 0.407037923373, 0.832315999354]
    n1_8: [-0.102669833076, 0.410730453495, 0.832315999354]
    n1_9: [-0.294279910394, 0.304368090297, 0.832315999354]
    n1_10: [-0.407037923373, 0.116450543102, 0.832315999354]
    n1_11: [-0.410730453495, -0.102669833076, 0.832315999354]
    n1_12: [-0.304368090297, -0.294279910394, 0.832315999354]
    n2_1: [-0.369090755644, 0.229204560739, 1.561266220164]
    n2_2: [-0.434244251059, 0.013951594441, 1.561266220164]
    n2_3: [-0.383042350085, -0.205039690321, 1.561266220164]
    n2_4: [-0.229204560739, -0.369090755644, 1.561266220164]
    n2_5: [-0.013951594441, -0.434244251059, 1.561266220164]
    n2_6: [0.205039690321, -0.383042350085, 1.561266220164]
    n2_7: [0.369090755644, -0.229204560739, 1.561266220164]
    n2_8: [0.434244251059, -0.013951594441, 1.561266220164]
    n2_9: [0.383042350085, 0.205039690321, 1.561266220164]
    n2_10: [0.229204560739, 0.369090755644, 1.561266220164]
    n2_11: [0.013951594441, 0.434244251059, 1.561266220164]
    n2_12: [-0.205039690321, 0.383042350085, 1.561266220164]
    n3_1: [0.251860574201, 0.233778700775, 2.345101995825]
    n3_2: [0.101228305082, 0.328388580835, 2.345101995825]
    n3_3: [-0.076528006635, 0.335007005857, 2.345101995825]
    n3_4: [-0.233778700775, 0.251860574201, 2.345101995825]
    n3_5: [-0.328388580835, 0.101228305082, 2.345101995825]
    n3_6: [-0.335007005857, -0.076528006635, 2.345101995825]
    n3_7: [-0.251860574201, -0.233778700775, 2.345101995825]
    n3_8: [-0.101228305082, -0.328388580835, 2.345101995825]
    n3_9: [0.076528006635, -0.335007005857, 2.345101995825]
    n3_10: [0.233778700775, -0.251860574201, 2.345101995825]
    n3_11: [0.328388580835, -0.101228305082, 2.345101995825]
    n3_12: [0.335007005857, 0.076528006635, 2.345101995825]
