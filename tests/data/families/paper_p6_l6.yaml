name: paper_p6_l6
metadata:
  source: "prismgen.model.families.prism(sides=6, stages=6, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 6-fold symmetric to 5.8e-13 m). Prestress scaled by 8 (rule: docs, 'Families')."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.129903810568, -0.225, 0.0]
      n03: [-0.129903810568, -0.225, 0.0]
      n04: [-0.259807621135, 0.0, 0.0]
      n05: [-0.129903810568, 0.225, 0.0]
      n06: [0.129903810568, 0.225, 0.0]
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.225, 0.129903810568, 0.0]
      n22: [0.0, 0.259807621135, 0.0]
      n23: [-0.225, 0.129903810568, 0.0]
      n24: [-0.225, -0.129903810568, 0.0]
      n25: [0.0, -0.259807621135, 0.0]
      n26: [0.225, -0.129903810568, 0.0]
      n2a: [0.259807621135, 0.0, 0.0]
      n2b: [0.129903810568, -0.225, 0.0]
      n2c: [-0.129903810568, -0.225, 0.0]
      n2d: [-0.259807621135, 0.0, 0.0]
      n2e: [-0.129903810568, 0.225, 0.0]
      n2f: [0.129903810568, 0.225, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n41: [0.225, 0.129903810568, 0.0]
      n42: [0.0, 0.259807621135, 0.0]
      n43: [-0.225, 0.129903810568, 0.0]
      n44: [-0.225, -0.129903810568, 0.0]
      n45: [0.0, -0.259807621135, 0.0]
      n46: [0.225, -0.129903810568, 0.0]
      n4a: [0.259807621135, 0.0, 0.0]
      n4b: [0.129903810568, -0.225, 0.0]
      n4c: [-0.129903810568, -0.225, 0.0]
      n4d: [-0.259807621135, 0.0, 0.0]
      n4e: [-0.129903810568, 0.225, 0.0]
      n4f: [0.129903810568, 0.225, 0.0]
  plate3:
    kind: free
    mass: 0.86
    nodes:
      n61: [0.225, 0.129903810568, 0.0]
      n62: [0.0, 0.259807621135, 0.0]
      n63: [-0.225, 0.129903810568, 0.0]
      n64: [-0.225, -0.129903810568, 0.0]
      n65: [0.0, -0.259807621135, 0.0]
      n66: [0.225, -0.129903810568, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n04, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n05, n14], length: 1.0, mass: 0.18, stage: 1}
  b15: {ends: [n06, n15], length: 1.0, mass: 0.18, stage: 1}
  b16: {ends: [n01, n16], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1e], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b24: {ends: [n24, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b25: {ends: [n25, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b26: {ends: [n26, n1f], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2b, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n2c, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n2d, n33], length: 1.0, mass: 0.18, stage: 3}
  b34: {ends: [n2e, n34], length: 1.0, mass: 0.18, stage: 3}
  b35: {ends: [n2f, n35], length: 1.0, mass: 0.18, stage: 3}
  b36: {ends: [n2a, n36], length: 1.0, mass: 0.18, stage: 3}
  b41: {ends: [n41, n3e], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b42: {ends: [n42, n3d], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b43: {ends: [n43, n3c], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b44: {ends: [n44, n3b], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b45: {ends: [n45, n3a], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b46: {ends: [n46, n3f], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b51: {ends: [n4b, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n4c, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n4d, n53], length: 1.0, mass: 0.18, stage: 5}
  b54: {ends: [n4e, n54], length: 1.0, mass: 0.18, stage: 5}
  b55: {ends: [n4f, n55], length: 1.0, mass: 0.18, stage: 5}
  b56: {ends: [n4a, n56], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n61, n5e], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b62: {ends: [n62, n5d], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b63: {ends: [n63, n5c], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b64: {ends: [n64, n5b], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b65: {ends: [n65, n5a], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b66: {ends: [n66, n5f], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
cables:
  a1_1: {route: [n02, n12, n25], law: tension, tension: 520.0, kind: active}
  a1_2: {route: [n03, n13, n24], law: tension, tension: 520.0, kind: active}
  a1_3: {route: [n04, n14, n23], law: tension, tension: 520.0, kind: active}
  a1_4: {route: [n05, n15, n22], law: tension, tension: 520.0, kind: active}
  a1_5: {route: [n06, n16, n21], law: tension, tension: 520.0, kind: active}
  a1_6: {route: [n01, n11, n26], law: tension, tension: 520.0, kind: active}
  p1_1: {route: [n03, n1b, n25], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n04, n1c, n24], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n05, n1d, n23], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n06, n1e, n22], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_5: {route: [n01, n1f, n21], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_6: {route: [n02, n1a, n26], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1f, n16, n1e, n15, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 4.204316293275222, kind: saddle}
  a2_1: {route: [n2b, n32, n45], law: tension, tension: 520.0, kind: active}
  a2_2: {route: [n2c, n33, n44], law: tension, tension: 520.0, kind: active}
  a2_3: {route: [n2d, n34, n43], law: tension, tension: 520.0, kind: active}
  a2_4: {route: [n2e, n35, n42], law: tension, tension: 520.0, kind: active}
  a2_5: {route: [n2f, n36, n41], law: tension, tension: 520.0, kind: active}
  a2_6: {route: [n2a, n31, n46], law: tension, tension: 520.0, kind: active}
  p2_1: {route: [n2c, n3b, n45], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_2: {route: [n2d, n3c, n44], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_3: {route: [n2e, n3d, n43], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_4: {route: [n2f, n3e, n42], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_5: {route: [n2a, n3f, n41], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_6: {route: [n2b, n3a, n46], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s2: {route: [n31, n3f, n36, n3e, n35, n3d, n34, n3c, n33, n3b, n32, n3a], closed: true, law: length, length: 4.20431629327531, kind: saddle}
  a3_1: {route: [n4b, n52, n65], law: tension, tension: 520.0, kind: active}
  a3_2: {route: [n4c, n53, n64], law: tension, tension: 520.0, kind: active}
  a3_3: {route: [n4d, n54, n63], law: tension, tension: 520.0, kind: active}
  a3_4: {route: [n4e, n55, n62], law: tension, tension: 520.0, kind: active}
  a3_5: {route: [n4f, n56, n61], law: tension, tension: 520.0, kind: active}
  a3_6: {route: [n4a, n51, n66], law: tension, tension: 520.0, kind: active}
  p3_1: {route: [n4c, n5b, n65], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_2: {route: [n4d, n5c, n64], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_3: {route: [n4e, n5d, n63], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_4: {route: [n4f, n5e, n62], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_5: {route: [n4a, n5f, n61], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_6: {route: [n4b, n5a, n66], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s3: {route: [n51, n5f, n56, n5e, n55, n5d, n54, n5c, n53, n5b, n52, n5a], closed: true, law: length, length: 4.20431629327491, kind: saddle}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a1_5.tension, a1_6.tension, a2_1.tension, a2_2.tension, a2_3.tension, a2_4.tension, a2_5.tension, a2_6.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension, a3_5.tension, a3_6.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.455089095906
    plate1.phi_z: -0.144050651824
    plate2.z: 2.914995868043
    plate2.phi_z: -0.289099730847
    plate3.z: 4.379516106809
    plate3.phi_z: -0.435140315497
  nodes:
    n11: [0.288262441007, 0.229800846957, 0.876401011965]
    n12: [0.34314459178, -0.13474217339, 0.876401011965]
    n13: [0.054882150773, -0.364543020347, 0.876401011965]
    n14: [-0.288262441007, -0.229800846957, 0.876401011965]
    n15: [-0.34314459178, 0.13474217339, 0.876401011965]
    n16: [-0.054882150773, 0.364543020347, 0.876401011965]
    n1e: [-0.202944673357, 0.296544895459, 0.581867187975]
    n1d: [-0.358287749509, -0.027482794961, 0.581867187975]
    n1c: [-0.155343076152, -0.32402769042, 0.581867187975]
    n1b: [0.202944673357, -0.296544895459, 0.581867187975]
    n1a: [0.358287749509, 0.027482794961, 0.581867187975]
    n1f: [0.155343076152, 0.32402769042, 0.581867187975]
    n31: [0.316428199412, 0.180158430001, 2.334795517467]
    n32: [0.314235876793, -0.183955644164, 2.334795517467]
    n33: [-0.002192322619, -0.364114074166, 2.334795517467]
    n34: [-0.316428199412, -0.180158430001, 2.334795517467]
    n35: [-0.314235876793, 0.183955644164, 2.334795517467]
    n36: [0.002192322619, 0.364114074166, 2.334795517467]
    n3e: [-0.152944096695, 0.320732285994, 2.038830525537]
    n3d: [-0.354234355832, 0.027912669901, 2.038830525537]
    n3c: [-0.201290259137, -0.292819616093, 2.038830525537]
    n3b: [0.152944096695, -0.320732285994, 2.038830525537]
    n3a: [0.354234355832, -0.027912669901, 2.038830525537]
    n3f: [0.201290259137, 0.292819616093, 2.038830525537]
    n51: [0.336542100252, 0.127149090388, 3.797857562305]
    n52: [0.27838539247, -0.227879463067, 3.797857562305]
    n53: [-0.058156707782, -0.355028553455, 3.797857562305]
    n54: [-0.336542100252, -0.127149090388, 3.797857562305]
    n55: [-0.27838539247, 0.227879463067, 3.797857562305]
    n56: [0.058156707782, 0.355028553455, 3.797857562305]
    n5e: [-0.100128504232, 0.336918847567, 3.500538761651]
    n5d: [-0.341844533123, 0.081745595476, 3.500538761651]
    n5c: [-0.241716028891, -0.255173252091, 3.500538761651]
    n5b: [0.100128504232, -0.336918847567, 3.500538761651]
    n5a: [0.341844533123, -0.081745595476, 3.500538761651]
    n5f: [0.241716028891, 0.255173252091, 3.500538761651]
