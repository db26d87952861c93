name: paper_p12_l2
metadata:
  source: "prismgen.model.families.prism(sides=12, stages=2, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric twist; rig actuation: stable, no bar collisions; 12-fold symmetric to 9.4e-13 m)."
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
  plate:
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
cables:
  a1: {route: [n0_2, n1_2, n2_11], law: tension, tension: 65.0, kind: active}
  a2: {route: [n0_3, n1_3, n2_10], law: tension, tension: 65.0, kind: active}
  a3: {route: [n0_4, n1_4, n2_9], law: tension, tension: 65.0, kind: active}
  a4: {route: [n0_5, n1_5, n2_8], law: tension, tension: 65.0, kind: active}
  a5: {route: [n0_6, n1_6, n2_7], law: tension, tension: 65.0, kind: active}
  a6: {route: [n0_7, n1_7, n2_6], law: tension, tension: 65.0, kind: active}
  a7: {route: [n0_8, n1_8, n2_5], law: tension, tension: 65.0, kind: active}
  a8: {route: [n0_9, n1_9, n2_4], law: tension, tension: 65.0, kind: active}
  a9: {route: [n0_10, n1_10, n2_3], law: tension, tension: 65.0, kind: active}
  a10: {route: [n0_11, n1_11, n2_2], law: tension, tension: 65.0, kind: active}
  a11: {route: [n0_12, n1_12, n2_1], law: tension, tension: 65.0, kind: active}
  a12: {route: [n0_1, n1_1, n2_12], law: tension, tension: 65.0, kind: active}
  p1: {route: [n0_3, n1_b, n2_11], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p2: {route: [n0_4, n1_c, n2_10], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p3: {route: [n0_5, n1_d, n2_9], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p4: {route: [n0_6, n1_e, n2_8], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p5: {route: [n0_7, n1_f, n2_7], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p6: {route: [n0_8, n1_g, n2_6], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p7: {route: [n0_9, n1_h, n2_5], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p8: {route: [n0_10, n1_i, n2_4], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p9: {route: [n0_11, n1_j, n2_3], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p10: {route: [n0_12, n1_k, n2_2], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p11: {route: [n0_1, n1_l, n2_1], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p12: {route: [n0_2, n1_a, n2_12], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  s: {route: [n1_1, n1_l, n1_12, n1_k, n1_11, n1_j, n1_10, n1_i, n1_9, n1_h, n1_8, n1_g, n1_7, n1_f, n1_6, n1_e, n1_5, n1_d, n1_4, n1_c, n1_3, n1_b, n1_2, n1_a], closed: true, law: length, length: 9.080724839859153, kind: saddle}
inputs: [a1.tension, a2.tension, a3.tension, a4.tension, a5.tension, a6.tension, a7.tension, a8.tension, a9.tension, a10.tension, a11.tension, a12.tension]
actuation: rig
initial_guess:
  coordinates:
    plate.z: 1.496271081125
    plate.phi_z: -0.044966953884
  nodes:
    n1_1: [0.284429767318, 0.236549562579, 0.928536497972]
    n1_2: [0.364598185379, 0.062643046789, 0.928536497972]
    n1_3: [0.347072814106, -0.1280486228, 0.928536497972]
    n1_4: [0.236549562579, -0.284429767318, 0.928536497972]
    n1_5: [0.062643046789, -0.364598185379, 0.928536497972]
    n1_6: [-0.1280486228, -0.347072814106, 0.928536497972]
    n1_7: [-0.284429767318, -0.236549562579, 0.928536497972]
    n1_8: [-0.364598185379, -0.062643046789, 0.928536497972]
    n1_9: [-0.347072814106, 0.1280486228, 0.928536497972]
    n1_10: [-0.236549562579, 0.284429767318, 0.928536497972]
    n1_11: [-0.062643046789, 0.364598185379, 0.928536497972]
    n1_12: [0.1280486228, 0.347072814106, 0.928536497972]
    n1_k: [0.049992771799, 0.351370419287, 0.562896830461]
    n1_j: [-0.13239019926, 0.32929209514, 0.562896830461]
    n1_i: [-0.279299323341, 0.218980220027, 0.562896830461]
    n1_h: [-0.351370419287, 0.049992771799, 0.562896830461]
    n1_g: [-0.32929209514, -0.13239019926, 0.562896830461]
    n1_f: [-0.218980220027, -0.279299323341, 0.562896830461]
    n1_e: [-0.049992771799, -0.351370419287, 0.562896830461]
    n1_d: [0.13239019926, -0.32929209514, 0.562896830461]
    n1_c: [0.279299323341, -0.218980220027, 0.562896830461]
    n1_b: [0.351370419287, -0.049992771799, 0.562896830461]
    n1_a: [0.32929209514, 0.13239019926, 0.562896830461]
    n1_l: [0.218980220027, 0.279299323341, 0.562896830461]
