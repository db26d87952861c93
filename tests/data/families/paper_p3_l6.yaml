name: paper_p3_l6
metadata:
  source: "prismgen.model.families.prism(sides=3, stages=6, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 3-fold symmetric to 5.8e-13 m). Prestress scaled by 10 (rule: docs, 'Families')."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [-0.129903810568, -0.225, 0.0]
      n03: [-0.129903810568, 0.225, 0.0]
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.129903810568, 0.225, 0.0]
      n22: [-0.259807621135, 0.0, 0.0]
      n23: [0.129903810568, -0.225, 0.0]
      n2a: [0.259807621135, 0.0, 0.0]
      n2b: [-0.129903810568, -0.225, 0.0]
      n2c: [-0.129903810568, 0.225, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n41: [0.129903810568, 0.225, 0.0]
      n42: [-0.259807621135, 0.0, 0.0]
      n43: [0.129903810568, -0.225, 0.0]
      n4a: [0.259807621135, 0.0, 0.0]
      n4b: [-0.129903810568, -0.225, 0.0]
      n4c: [-0.129903810568, 0.225, 0.0]
  plate3:
    kind: free
    mass: 0.86
    nodes:
      n61: [0.129903810568, 0.225, 0.0]
      n62: [-0.259807621135, 0.0, 0.0]
      n63: [0.129903810568, -0.225, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n01, n13], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2b, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n2c, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n2a, n33], length: 1.0, mass: 0.18, stage: 3}
  b41: {ends: [n41, n3b], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b42: {ends: [n42, n3a], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b43: {ends: [n43, n3c], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b51: {ends: [n4b, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n4c, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n4a, n53], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n61, n5b], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b62: {ends: [n62, n5a], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b63: {ends: [n63, n5c], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
cables:
  a1_1: {route: [n02, n12, n22], law: tension, tension: 650.0, kind: active}
  a1_2: {route: [n03, n13, n21], law: tension, tension: 650.0, kind: active}
  a1_3: {route: [n01, n11, n23], law: tension, tension: 650.0, kind: active}
  p1_1: {route: [n03, n1b, n22], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n01, n1c, n21], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n02, n1a, n23], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 1.7676113266623361, kind: saddle}
  a2_1: {route: [n2b, n32, n42], law: tension, tension: 650.0, kind: active}
  a2_2: {route: [n2c, n33, n41], law: tension, tension: 650.0, kind: active}
  a2_3: {route: [n2a, n31, n43], law: tension, tension: 650.0, kind: active}
  p2_1: {route: [n2c, n3b, n42], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_2: {route: [n2a, n3c, n41], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p2_3: {route: [n2b, n3a, n43], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  s2: {route: [n31, n3c, n33, n3b, n32, n3a], closed: true, law: length, length: 1.767611326662485, kind: saddle}
  a3_1: {route: [n4b, n52, n62], law: tension, tension: 650.0, kind: active}
  a3_2: {route: [n4c, n53, n61], law: tension, tension: 650.0, kind: active}
  a3_3: {route: [n4a, n51, n63], law: tension, tension: 650.0, kind: active}
  p3_1: {route: [n4c, n5b, n62], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_2: {route: [n4a, n5c, n61], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  p3_3: {route: [n4b, n5a, n63], law: tension, tension: 900.0, stiffness: 1800.0, kind: passive}
  s3: {route: [n51, n5c, n53, n5b, n52, n5a], closed: true, law: length, length: 1.7676113266642555, kind: saddle}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a2_1.tension, a2_2.tension, a2_3.tension, a3_1.tension, a3_2.tension, a3_3.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.595464402162
    plate1.phi_z: -0.408343426547
    plate2.z: 3.191188757747
    plate2.phi_z: -0.816995162028
    plate3.z: 4.78717534564
    plate3.phi_z: -1.225942745578
  nodes:
    n11: [0.163527628505, 0.029194136113, 0.921565695829]
    n12: [-0.056480950737, -0.156216148563, 0.921565695829]
    n13: [-0.107046677768, 0.127022012449, 0.921565695829]
    n1b: [-0.18515881451, 0.015152984771, 0.686924356769]
    n1a: [0.0794565375, -0.167928729486, 0.686924356769]
    n1c: [0.10570227701, 0.152775744715, 0.686924356769]
    n31: [0.161360243237, -0.038738938662, 2.517232032681]
    n32: [-0.114229026615, -0.120372600473, 2.517232032681]
    n33: [-0.047131216622, 0.159111539135, 2.517232032681]
    n3b: [-0.163596122157, 0.08800660504, 2.282529911161]
    n3a: [0.005582105413, -0.185681700268, 2.282529911161]
    n3c: [0.158014016744, 0.097675095228, 2.282529911161]
    n51: [0.132149659056, -0.100093836479, 4.113159233168]
    n52: [-0.152758634681, -0.064398043605, 4.113159233168]
    n53: [0.020608975625, 0.164491880084, 4.113159233168]
    n5b: [-0.114627807744, 0.146168364771, 3.878396969771]
    n5a: [-0.069271613249, -0.172354775872, 3.878396969771]
    n5c: [0.183899420994, 0.026186411101, 3.878396969771]
