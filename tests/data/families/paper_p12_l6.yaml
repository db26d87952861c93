name: paper_p12_l6
metadata:
  source: "prismgen.model.families.prism(sides=12, stages=6, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 12-fold symmetric to 9.4e-13 m). Prestress scaled by 10 (rule: docs, 'Families')."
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
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n2_1: [0.250954891121, 0.067243160413, 0.0]
      n2_2: [0.183711730709, 0.183711730709, 0.0]
      n2_3: [0.067243160413, 0.250954891121, 0.0]
      n2_4: [-0.067243160413, 0.250954891121, 0.0]
      n2_5: [-0.183711730709, 0.183711730709, 0.0]
      n2_6: [-0.250954891121, 0.067243160413, 0.0]
      n2_7: [-0.250954891121, -0.067243160413, 0.0]
      n2_8: [-0.183711730709, -0.183711730709, 0.0]
      n2_9: [-0.067243160413, -0.250954891121, 0.0]
      n2_10: [0.067243160413, -0.250954891121, 0.0]
      n2_11: [0.183711730709, -0.183711730709, 0.0]
      n2_12: [0.250954891121, -0.067243160413, 0.0]
      n2_a: [0.259807621135, 0.0, 0.0]
      n2_b: [0.225, -0.129903810568, 0.0]
      n2_c: [0.129903810568, -0.225, 0.0]
      n2_d: [0.0, -0.259807621135, 0.0]
      n2_e: [-0.129903810568, -0.225, 0.0]
      n2_f: [-0.225, -0.129903810568, 0.0]
      n2_g: [-0.259807621135, 0.0, 0.0]
      n2_h: [-0.225, 0.129903810568, 0.0]
      n2_i: [-0.129903810568, 0.225, 0.0]
      n2_j: [0.0, 0.259807621135, 0.0]
      n2_k: [0.129903810568, 0.225, 0.0]
      n2_l: [0.225, 0.129903810568, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n4_1: [0.250954891121, 0.067243160413, 0.0]
      n4_2: [0.183711730709, 0.183711730709, 0.0]
      n4_3: [0.067243160413, 0.250954891121, 0.0]
      n4_4: [-0.067243160413, 0.250954891121, 0.0]
      n4_5: [-0.183711730709, 0.183711730709, 0.0]
      n4_6: [-0.250954891121, 0.067243160413, 0.0]
      n4_7: [-0.250954891121, -0.067243160413, 0.0]
      n4_8: [-0.183711730709, -0.183711730709, 0.0]
      n4_9: [-0.067243160413, -0.250954891121, 0.0]
      n4_10: [0.067243160413, -0.250954891121, 0.0]
      n4_11: [0.183711730709, -0.183711730709, 0.0]
      n4_12: [0.250954891121, -0.067243160413, 0.0]
      n4_a: [0.259807621135, 0.0, 0.0]
      n4_b: [0.225, -0.129903810568, 0.0]
      n4_c: [0.129903810568, -0.225, 0.0]
      n4_d: [0.0, -0.259807621135, 0.0]
      n4_e: [-0.129903810568, -0.225, 0.0]
      n4_f: [-0.225, -0.129903810568, 0.0]
      n4_g: [-0.259807621135, 0.0, 0.0]
      n4_h: [-0.225, 0.129903810568, 0.0]
      n4_i: [-0.129903810568, 0.225, 0.0]
      n4_j: [0.0, 0.259807621135, 0.0]
      n4_k: [0.129903810568, 0.225, 0.0]
      n4_l: [0.225, 0.129903810568, 0.0]
  plate3:
    kind: free
    mass: 0.86
    nodes:
      n6_1: [0.250954891121, 0.067243160413, 0.0]
      n6_2: [0.183711730709, 0.183711730709, 0.0]
      n6_3: [0.067243160413, 0.250954891121, 0.0]
      n6_4: [-0.067243160413, 0.250954891121, 0.0]
      n6_5: [-0.183711730709, 0.183711730709, 0.0]
      n6_6: [-0.250954891121, 0.067243160413, 0.0]
      n6_7: [-0.250954891121, -0.067243160413, 0.0]
      n6_8: [-0.183711730709, -0.183711730709, 0.0]
      n6_9: [-0.067243160413, -0.250954891121, 0.0]
      n6_10: [0.067243160413, -0.250954891121, 0.0]
      n6_11: [0.183711730709, -0.183711730709, 0.0]
      n6_12: [0.250954891121, -0.067243160413, 0.0]
bars:
  b1_1: {ends: [n0_2, n1_1], length: 1.0, mass: 0.18, stage: 1}
  b1_2: {ends: [n0_3, n1_2], length: 1.0, mass: 0.18, stage: 1}
  b1_3: {ends: [n0_4, n1_3], length: 1.0, mass: 0.18, stage: 1}
  b1_4: {ends: [n0_5, n1_4], length: 1.0, mass: 0.18, stage: 1}
  b1_5: {ends: [n0_6, n1_5], length: 1.0, mass: 0.18, stage: 1}
  b1_6: {ends: [n0_7, n1_6], length: 1.0, mass: 0.18, stage: 1}
  b1_7: {ends: [n0_8, n1_7], length: 1.0, mass: 0.18, stage: 1}
  b1_8: {ends: [n0_9, n1_8], length: 1.0, mass: 0.18, stage: 1}
  b1_9: {ends: [n0_10, n1_9], length: 1.0, mass: 0.18, stage: 1}
  b1_10: {ends: [n0_11, n1_10], length: 1.0, mass: 0.18, stage: 1}
  b1_11: {ends: [n0_12, n1_11], length: 1.0, mass: 0.18, stage: 1}
  b1_12: {ends: [n0_1, n1_12], length: 1.0, mass: 0.18, stage: 1}
  b2_1: {ends: [n2_1, n1_k], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_2: {ends: [n2_2, n1_j], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_3: {ends: [n2_3, n1_i], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_4: {ends: [n2_4, n1_h], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_5: {ends: [n2_5, n1_g], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_6: {ends: [n2_6, n1_f], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_7: {ends: [n2_7, n1_e], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_8: {ends: [n2_8, n1_d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_9: {ends: [n2_9, n1_c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_10: {ends: [n2_10, n1_b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_11: {ends: [n2_11, n1_a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b2_12: {ends: [n2_12, n1_l], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b3_1: {ends: [n2_b, n3_1], length: 1.0, mass: 0.18, stage: 3}
  b3_2: {ends: [n2_c, n3_2], length: 1.0, mass: 0.18, stage: 3}
  b3_3: {ends: [n2_d, n3_3], length: 1.0, mass: 0.18, stage: 3}
  b3_4: {ends: [n2_e, n3_4], length: 1.0, mass: 0.18, stage: 3}
  b3_5: {ends: [n2_f, n3_5], length: 1.0, mass: 0.18, stage: 3}
  b3_6: {ends: [n2_g, n3_6], length: 1.0, mass: 0.18, stage: 3}
  b3_7: {ends: [n2_h, n3_7], length: 1.0, mass: 0.18, stage: 3}
  b3_8: {ends: [n2_i, n3_8], length: 1.0, mass: 0.18, stage: 3}
  b3_9: {ends: [n2_j, n3_9], length: 1.0, mass: 0.18, stage: 3}
  b3_10: {ends: [n2_k, n3_10], length: 1.0, mass: 0.18, stage: 3}
  b3_11: {ends: [n2_l, n3_11], length: 1.0, mass: 0.18, stage: 3}
  b3_12: {ends: [n2_a, n3_12], length: 1.0, mass: 0.18, stage: 3}
  b4_1: {ends: [n4_1, n3_k], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_2: {ends: [n4_2, n3_j], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_3: {ends: [n4_3, n3_i], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_4: {ends: [n4_4, n3_h], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_5: {ends: [n4_5, n3_g], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_6: {ends: [n4_6, n3_f], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_7: {ends: [n4_7, n3_e], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_8: {ends: [n4_8, n3_d], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_9: {ends: [n4_9, n3_c], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_10: {ends: [n4_10, n3_b], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_11: {ends: [n4_11, n3_a], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b4_12: {ends: [n4_12, n3_l], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b5_1: {ends: [n4_b, n5_1], length: 1.0, mass: 0.18, stage: 5}
  b5_2: {ends: [n4_c, n5_2], length: 1.0, mass: 0.18, stage: 5}
  b5_3: {ends: [n4_d, n5_3], length: 1.0, mass: 0.18, stage: 5}
  b5_4: {ends: [n4_e, n5_4], length: 1.0, mass: 0.18, stage: 5}
  b5_5: {ends: [n4_f, n5_5], length: 1.0, mass: 0.18, stage: 5}
  b5_6: {ends: [n4_g, n5_6], length: 1.0, mass: 0.18, stage: 5}
  b5_7: {ends: [n4_h, n5_7], length: 1.0, mass: 0.18, stage: 5}
  b5_8: {ends: [n4_i, n5_8], length: 1.0, mass: 0.18, stage: 5}
  b5_9: {ends: [n4_j, n5_9], length: 1.0, mass: 0.18, stage: 5}
  b5_10: {ends: [n4_k, n5_10], length: 1.0, mass: 0.18, stage: 5}
  b5_11: {ends: [n4_l, n5_11], length: 1.0, mass: 0.18, stage: 5}
  b5_12: {ends: [n4_a, n5_12], length: 1.0, mass: 0.18, stage: 5}
  b6_1: {ends: [n6_1, n5_k], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_2: {ends: [n6_2, n5_j], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_3: {ends: [n6_3, n5_i], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_4: {ends: [n6_4, n5_h], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_5: {ends: [n6_5, n5_g], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_6: {ends: [n6_6, n5_f], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_7: {ends: [n6_7, n5_e], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_8: {ends: [n6_8, n5_d], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_9: {ends: [n6_9, n5_c], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_10: {ends: [n6_10, n5_b], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_11: {ends: [n6_11, n5_a], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b6_12: {ends: [n6_12, n5_l], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
cables:
  a1_1: {route: [n0_2, n1_2, n2_11], law: tension, tension: 650.0, kind: active}
  a1_2: {route: [n0_3, n1_3, n2_10], law: tension, tension: 650.0, kind: active}
  a1_3: {route: [n0_4, n1_4, n2_9], law: tension, tension: 650.0, kind: active}
  a1_4: {route: [n0_5, n1_5, n2_8], law: tension, tension: 650.0, kind: active}
  a1_5: {route: [n0_6, n1_6, n2_7], law: tension, tension: 650.0, kind: active}
  a1_6: {route: [n0_7, n1_7, n2_6], law: tension, tension: 650.0, kind: active}
  a1_7: {route: [n0_8, n1_8, n2_5], law: tension, tension: 650.0, kind: active}
  a1_8: {route: [n0_9, n1_9, n2_4], law: tension, tension: 650.0, kind: active}
  a1_9: {route: [n0_10, n1_10, n2_3], law: tension, tension: 650.0, kind: active}
  a1_10: {route: [n0_11, n1_11, n2_2], law: tension, tension: 650.0, kind: active}
  a1_11: {route: [n0_12, n1_12, n2_1], law: tension, tension: 650.0, kind: active}
  a1_12: {route: [n0_1, n1_1, n2_12], law: tension, tension: 650.0, kind: active}
  p1_1: {route: [n0_3, n1_b, n2_11], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n0_4, n1_c, n2_10], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n0_5, n1_d, n2_9], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n0_6, n1_e, n2_8], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_5: {route: [n0_7, n1_f, n2_7], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_6: {route: [n0_8, n1_g, n2_6], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_7: {route: [n0_9, n1_h, n2_5], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_8: {route: [n0_10, n1_i, n2_4], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_9: {route: [n0_11, n1_j, n2_3], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_10: {route: [n0_12, n1_k, n2_2], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_11: {route: [n0_1, n1_l, n2_1], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_12: {route: [n0_2, n1_a, n2_12], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n1_1, n1_l, n1_12, n1_k, n1_11, n1_j, n1_10, n1_i, n1_9, n1_h, n1_8, n1_g, n1_7, n1_f, n1_6, n1_e, n1_5, n1_d, n1_4, n1_c, n1_3, n1_b, n1_2, n1_a], closed: true, law: length, length: 9.080724839859153, kind: saddle}
  a2_1: {route: [n2_b, n3_2, n4_11], law: tension, tension: 650.0, kind: active}
  a2_2: {route: [n2_c, n3_3, n4_10], law: tension, tension: 650.0, kind: active}
  a2_3: {route: [n2_d, n3_4, n4_9], law: tension, tension: 650.0, kind: active}
  a2_4: {route: [n2_e, n3_5, n4_8], law: tension, tension: 650.0, kind: active}
  a2_5: {route: [n2_f, n3_6, n4_7], law: tension, tension: 650.0, kind: active}
  a2_6: {route: [n2_g, n3_7, n4_6], law: tension, tension: 650.0, kind: active}
  a2_7: {route: [n2_h, n3_8, n4_5], law: tension, tension: 650.0, kind: active}
  a2_8: {route: [n2_i, n3_9, n4_4], law: tension, tension: 650.0, kind: active}
  a2_9: {route: [n2_j, n3_10, n4_3], law: tension, tension: 650.0, kind: active}
  a2_10: {route: [n2_k, n3_11, n4_2], law: tension, tension: 650.0, kind: active}
  a2_11: {route: [n2_l, n3_12, n4_1], law: tension, tension: 650.0, kind: active}
  a2_12: {route: [n2_a, n3_1, n4_12], law: tension, tension: 650.0, kind: active}
  p2_1: {route: [n2_c, n3_b, n4_11], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_2: {route: [n2_d, n3_c, n4_10], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_3: {route: [n2_e, n3_d, n4_9], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_4: {route: [n2_f, n3_e, n4_8], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_5: {route: [n2_g, n3_f, n4_7], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_6: {route: [n2_h, n3_g, n4_6], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_7: {route: [n2_i, n3_h, n4_5], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_8: {route: [n2_j, n3_i, n4_4], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_9: {route: [n2_k, n3_j, n4_3], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_10: {route: [n2_l, n3_k, n4_2], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_11: {route: [n2_a, n3_l, n4_1], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_12: {route: [n2_b, n3_a, n4_12], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  s2: {route: [n3_1, n3_l, n3_12, n3_k, n3_11, n3_j, n3_10, n3_i, n3_9, n3_h, n3_8, n3_g, n3_7, n3_f, n3_6, n3_e, n3_5, n3_d, n3_4, n3_c, n3_3, n3_b, n3_2, n3_a], closed: true, law: length, length: 9.080724839859146, kind: saddle}
  a3_1: {route: [n4_b, n5_2, n6_11], law: tension, tension: 650.0, kind: active}
  a3_2: {route: [n4_c, n5_3, n6_10], law: tension, tension: 650.0, kind: active}
  a3_3: {route: [n4_d, n5_4, n6_9], law: tension, tension: 650.0, kind: active}
  a3_4: {route: [n4_e, n5_5, n6_8], law: tension, tension: 650.0, kind: active}
  a3_5: {route: [n4_f, n5_6, n6_7], law: tension, tension: 650.0, kind: active}
  a3_6: {route: [n4_g, n5_7, n6_6], law: tension, tension: 650.0, kind: active}
  a3_7: {route: [n4_h, n5_8, n6_5], law: tension, tension: 650.0, kind: active}
  a3_8: {route: [n4_i, n5_9, n6_4], law: tension, tension: 650.0, kind: active}
  a3_9: {route: [n4_j, n5_10, n6_3], law: tension, tension: 650.0, kind: active}
  a3_10: {route: [n4_k, n5_11, n6_2], law: tension, tension: 650.0, kind: active}
  a3_11: {route: [n4_l, n5_12, n6_1], law: tension, tension: 650.0, kind: active}
  a3_12: {route: [n4_a, n5_1, n6_12], law: tension, tension: 650.0, kind: active}
  p3_1: {route: [n4_c, n5_b, n6_11], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_2: {route: [n4_d, n5_c, n6_10], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_3: {route: [n4_e, n5_d, n6_9], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_4: {route: [n4_f, n5_e, n6_8], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_5: {route: [n4_g, n5_f, n6_7], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_6: {route: [n4_h, n5_g, n6_6], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_7: {route: [n4_i, n5_h, n6_5], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_8: {route: [n4_j, n5_i, n6_4], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_9: {route: [n4_k, n5_j, n6_3], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_10: {route: [n4_l, n5_k, n6_2], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_11: {route: [n4_a, n5_l, n6_1], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_12: {route: [n4_b, n5_a, n6_12], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  s3: {route: [n5_1, n5_l, n5_12, n5_k, n5_11, n5_j, n5_10, n5_i, n5_9, n5_h, n5_8, n5_g, n5_7, n5_f, n5_6, n5_e, n5_5, n5_d, n5_4, n5_c, n5_3, n5_b, n5_2, n5_a], closed: true, law: length, length: 9.080724839859132, kind: saddle}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a1_5.tension, a1_6.tension, a1_7.tension, a1_8.tension, a1_9.tension, a1_10.tension, a1_11.tension, a1_12.tension, a2_1.tension, a2_2.tension, a2_3.tension, a2_4.tension, a2_5.tension, a2_6.tension, a2_7.tension, a2_8.tension, a2_9.tension, a2_10.tension, a2_11.tension, a2_12.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension, a3_5.tension, a3_6.tension, a3_7.tension, a3_8.tension, a3_9.tension, a3_10.tension, a3_11.tension, a3_12.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.508032518921
    plate1.phi_z: -0.144210422311
    plate2.z: 3.019521417573
    plate2.phi_z: -0.289094606961
    plate3.z: 4.534297764383
    plate3.phi_z: -0.434573087498
  nodes:
    n1_1: [0.289948788779, 0.201117068474, 0.941385591814]
    n1_2: [0.351661551116, 0.029198096043, 0.941385591814]
    n1_3: [0.319146884823, -0.150544482642, 0.941385591814]
    n1_4: [0.201117068474, -0.289948788779, 0.941385591814]
    n1_5: [0.029198096043, -0.351661551116, 0.941385591814]
    n1_6: [-0.150544482642, -0.319146884823, 0.941385591814]
    n1_7: [-0.289948788779, -0.201117068474, 0.941385591814]
    n1_8: [-0.351661551116, -0.029198096043, 0.941385591814]
    n1_9: [-0.319146884823, 0.150544482642, 0.941385591814]
    n1_10: [-0.201117068474, 0.289948788779, 0.941385591814]
    n1_11: [-0.029198096043, 0.351661551116, 0.941385591814]
    n1_12: [0.150544482642, 0.319146884823, 0.941385591814]
    n1_k: [0.07499291301, 0.338703308763, 0.574489828117]
    n1_j: [-0.104405886612, 0.33082212624, 0.574489828117]
    n1_i: [-0.25582921323, 0.234297422152, 0.574489828117]
    n1_h: [-0.338703308763, 0.07499291301, 0.574489828117]
    n1_g: [-0.33082212624, -0.104405886612, 0.574489828117]
    n1_f: [-0.234297422152, -0.25582921323, 0.574489828117]
    n1_e: [-0.07499291301, -0.338703308763, 0.574489828117]
    n1_d: [0.104405886612, -0.33082212624, 0.574489828117]
    n1_c: [0.25582921323, -0.234297422152, 0.574489828117]
    n1_b: [0.338703308763, -0.07499291301, 0.574489828117]
    n1_a: [0.33082212624, 0.104405886612, 0.574489828117]
    n1_l: [0.234297422152, 0.25582921323, 0.574489828117]
    n3_1: [0.314168199311, 0.152269029092, 2.451321042782]
    n3_2: [0.348212156211, -0.025215252252, 2.451321042782]
    n3_3: [0.288952947059, -0.195943127119, 2.451321042782]
    n3_4: [0.152269029092, -0.314168199311, 2.451321042782]
    n3_5: [-0.025215252252, -0.348212156211, 2.451321042782]
    n3_6: [-0.195943127119, -0.288952947059, 2.451321042782]
    n3_7: [-0.314168199311, -0.152269029092, 2.451321042782]
    n3_8: [-0.348212156211, 0.025215252252, 2.451321042782]
    n3_9: [-0.288952947059, 0.195943127119, 2.451321042782]
    n3_10: [-0.152269029092, 0.314168199311, 2.451321042782]
    n3_11: [0.025215252252, 0.348212156211, 2.451321042782]
    n3_12: [0.195943127119, 0.288952947059, 2.451321042782]
    n3_k: [0.125082886808, 0.320039777837, 2.084181365976]
    n3_j: [-0.051694931364, 0.339704021232, 2.084181365976]
    n3_i: [-0.214621134424, 0.268344846473, 2.084181365976]
    n3_h: [-0.320039777837, 0.125082886808, 2.084181365976]
    n3_g: [-0.339704021232, -0.051694931364, 2.084181365976]
    n3_f: [-0.268344846473, -0.214621134424, 2.084181365976]
    n3_e: [-0.125082886808, -0.320039777837, 2.084181365976]
    n3_d: [0.051694931364, -0.339704021232, 2.084181365976]
    n3_c: [0.214621134424, -0.268344846473, 2.084181365976]
    n3_b: [0.320039777837, -0.125082886808, 2.084181365976]
    n3_a: [0.339704021232, 0.051694931364, 2.084181365976]
    n3_l: [0.268344846473, 0.214621134424, 2.084181365976]
    n5_1: [0.330553169388, 0.100690013902, 3.964612640983]
    n5_2: [0.336612448942, -0.078076474748, 3.964612640983]
    n5_3: [0.25247669464, -0.23592243504, 3.964612640983]
    n5_4: [0.100690013902, -0.330553169388, 3.964612640983]
    n5_5: [-0.078076474748, -0.336612448942, 3.964612640983]
    n5_6: [-0.23592243504, -0.25247669464, 3.964612640983]
    n5_7: [-0.330553169388, -0.100690013902, 3.964612640983]
    n5_8: [-0.336612448942, 0.078076474748, 3.964612640983]
    n5_9: [-0.25247669464, 0.23592243504, 3.964612640983]
    n5_10: [-0.100690013902, 0.330553169388, 3.964612640983]
    n5_11: [0.078076474748, 0.336612448942, 3.964612640983]
    n5_12: [0.23592243504, 0.25247669464, 3.964612640983]
    n5_k: [0.171462816912, 0.294144856916, 3.597243011265]
    n5_j: [0.001418726793, 0.340468326938, 3.597243011265]
    n5_i: [-0.169005510025, 0.295563583708, 3.597243011265]
    n5_h: [-0.294144856916, 0.171462816912, 3.597243011265]
    n5_g: [-0.340468326938, 0.001418726793, 3.597243011265]
    n5_f: [-0.295563583708, -0.169005510025, 3.597243011265]
    n5_e: [-0.171462816912, -0.294144856916, 3.597243011265]
    n5_d: [-0.001418726793, -0.340468326938, 3.597243011265]
    n5_c: [0.169005510025, -0.295563583708, 3.597243011265]
    n5_b: [0.294144856916, -0.171462816912, 3.597243011265]
    n5_a: [0.340468326938, -0.001418726793, 3.597243011265]
    n5_l: [0.295563583708, 0.169005510025, 3.597243011265]
