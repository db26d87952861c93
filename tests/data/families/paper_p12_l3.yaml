name: paper_p12_l3
metadata:
  source: "prismgen.model.families.prism(sides=12, stages=3, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 12-fold symmetric to 9.4e-13 m). Prestress scaled by 2.5 (rule: docs, 'Families')."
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
      n3_1: [0.259807621135, 0.0, 0.0]
      n3_2: [0.225, -0.129903810568, 0.0]
      n3_3: [0.129903810568, -0.225, 0.0]
      n3_4: [0.0, -0.259807621135, 0.0]
      n3_5: [-0.129903810568, -0.225, 0.0]
      n3_6: [-0.225, -0.129903810568, 0.0]
      n3_7: [-0.259807621135, 0.0, 0.0]
      n3_8: [-0.225, 0.129903810568, 0.0]
      n3_9: [-0.129903810568, 0.225, 0.0]
      n3_10: [0.0, 0.259807621135, 0.0]
      n3_11: [0.129903810568, 0.225, 0.0]
      n3_12: [0.225, 0.129903810568, 0.0]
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
  b3_1: {ends: [n2_a, n3_2], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_2: {ends: [n2_b, n3_3], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_3: {ends: [n2_c, n3_4], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_4: {ends: [n2_d, n3_5], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_5: {ends: [n2_e, n3_6], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_6: {ends: [n2_f, n3_7], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_7: {ends: [n2_g, n3_8], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_8: {ends: [n2_h, n3_9], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_9: {ends: [n2_i, n3_10], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_10: {ends: [n2_j, n3_11], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_11: {ends: [n2_k, n3_12], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
  b3_12: {ends: [n2_l, n3_1], length: 1.0, mass: 0.18, joints: [universal, universal], stage: 3}
cables:
  a1_1: {route: [n0_2, n1_2, n2_11], law: tension, tension: 162.5, kind: active}
  a1_2: {route: [n0_3, n1_3, n2_10], law: tension, tension: 162.5, kind: active}
  a1_3: {route: [n0_4, n1_4, n2_9], law: tension, tension: 162.5, kind: active}
  a1_4: {route: [n0_5, n1_5, n2_8], law: tension, tension: 162.5, kind: active}
  a1_5: {route: [n0_6, n1_6, n2_7], law: tension, tension: 162.5, kind: active}
  a1_6: {route: [n0_7, n1_7, n2_6], law: tension, tension: 162.5, kind: active}
  a1_7: {route: [n0_8, n1_8, n2_5], law: tension, tension: 162.5, kind: active}
  a1_8: {route: [n0_9, n1_9, n2_4], law: tension, tension: 162.5, kind: active}
  a1_9: {route: [n0_10, n1_10, n2_3], law: tension, tension: 162.5, kind: active}
  a1_10: {route: [n0_11, n1_11, n2_2], law: tension, tension: 162.5, kind: active}
  a1_11: {route: [n0_12, n1_12, n2_1], law: tension, tension: 162.5, kind: active}
  a1_12: {route: [n0_1, n1_1, n2_12], law: tension, tension: 162.5, kind: active}
  p1_1: {route: [n0_3, n1_b, n2_11], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n0_4, n1_c, n2_10], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n0_5, n1_d, n2_9], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n0_6, n1_e, n2_8], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_5: {route: [n0_7, n1_f, n2_7], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_6: {route: [n0_8, n1_g, n2_6], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_7: {route: [n0_9, n1_h, n2_5], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_8: {route: [n0_10, n1_i, n2_4], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_9: {route: [n0_11, n1_j, n2_3], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_10: {route: [n0_12, n1_k, n2_2], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_11: {route: [n0_1, n1_l, n2_1], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  p1_12: {route: [n0_2, n1_a, n2_12], law: tension, tension: 225.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n1_1, n1_l, n1_12, n1_k, n1_11, n1_j, n1_10, n1_i, n1_9, n1_h, n1_8, n1_g, n1_7, n1_f, n1_6, n1_e, n1_5, n1_d, n1_4, n1_c, n1_3, n1_b, n1_2, n1_a], closed: true, law: length, length: 9.080724839859153, kind: saddle}
  a3_1: {route: [n2_a, n3_1], law: tension, tension: 162.5, kind: active}
  a3_2: {route: [n2_b, n3_2], law: tension, tension: 162.5, kind: active}
  a3_3: {route: [n2_c, n3_3], law: tension, tension: 162.5, kind: active}
  a3_4: {route: [n2_d, n3_4], law: tension, tension: 162.5, kind: active}
  a3_5: {route: [n2_e, n3_5], law: tension, tension: 162.5, kind: active}
  a3_6: {route: [n2_f, n3_6], law: tension, tension: 162.5, kind: active}
  a3_7: {route: [n2_g, n3_7], law: tension, tension: 162.5, kind: active}
  a3_8: {route: [n2_h, n3_8], law: tension, tension: 162.5, kind: active}
  a3_9: {route: [n2_i, n3_9], law: tension, tension: 162.5, kind: active}
  a3_10: {route: [n2_j, n3_10], law: tension, tension: 162.5, kind: active}
  a3_11: {route: [n2_k, n3_11], law: tension, tension: 162.5, kind: active}
  a3_12: {route: [n2_l, n3_12], law: tension, tension: 162.5, kind: active}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a1_5.tension, a1_6.tension, a1_7.tension, a1_8.tension, a1_9.tension, a1_10.tension, a1_11.tension, a1_12.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension, a3_5.tension, a3_6.tension, a3_7.tension, a3_8.tension, a3_9.tension, a3_10.tension, a3_11.tension, a3_12.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.501193904581
    plate1.phi_z: -0.11091668787
    plate2.z: 2.410058353196
    plate2.phi_z: -1.450912686079
  nodes:
    n1_1: [0.289169323218, 0.217339981592, 0.935576852409]
    n1_2: [0.359097970698, 0.043637283708, 0.935576852409]
    n1_3: [0.332806606926, -0.141757989106, 0.935576852409]
    n1_4: [0.217339981592, -0.289169323218, 0.935576852409]
    n1_5: [0.043637283708, -0.359097970698, 0.935576852409]
    n1_6: [-0.141757989106, -0.332806606926, 0.935576852409]
    n1_7: [-0.289169323218, -0.217339981592, 0.935576852409]
    n1_8: [-0.359097970698, -0.043637283708, 0.935576852409]
    n1_9: [-0.332806606926, 0.141757989106, 0.935576852409]
    n1_10: [-0.217339981592, 0.289169323218, 0.935576852409]
    n1_11: [-0.043637283708, 0.359097970698, 0.935576852409]
    n1_12: [0.141757989106, 0.332806606926, 0.935576852409]
    n1_k: [0.064424911026, 0.346481402062, 0.569283273657]
    n1_j: [-0.117447091446, 0.332274151637, 0.569283273657]
    n1_i: [-0.267849240611, 0.229034310616, 0.569283273657]
    n1_h: [-0.346481402062, 0.064424911026, 0.569283273657]
    n1_g: [-0.332274151637, -0.117447091446, 0.569283273657]
    n1_f: [-0.229034310616, -0.267849240611, 0.569283273657]
    n1_e: [-0.064424911026, -0.346481402062, 0.569283273657]
    n1_d: [0.117447091446, -0.332274151637, 0.569283273657]
    n1_c: [0.267849240611, -0.229034310616, 0.569283273657]
    n1_b: [0.346481402062, -0.064424911026, 0.569283273657]
    n1_a: [0.332274151637, 0.117447091446, 0.569283273657]
    n1_l: [0.229034310616, 0.267849240611, 0.569283273657]
