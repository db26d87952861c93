name: paper_p5_l6
metadata:
  source: "prismgen.model.families.prism(sides=5, stages=6, pattern='paper', bar_length_m=1.0, radius_m=0.2598076211353316)"
  notes: "Generated. Masses, tensions and stiffness from Table 1 of Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56. See docs/topology-format.md, 'Families'. initial_guess is the form-found equilibrium (symmetric newton; rig actuation: stable, no bar collisions; 5-fold symmetric to 4.9e-13 m). Prestress scaled by 8 (rule: docs, 'Families')."
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259807621135, 0.0, 0.0]
      n02: [0.080284970199, -0.247091731064, 0.0]
      n03: [-0.210188780767, -0.152711088137, 0.0]
      n04: [-0.210188780767, 0.152711088137, 0.0]
      n05: [0.080284970199, 0.247091731064, 0.0]
  plate1:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.210188780767, 0.152711088137, 0.0]
      n22: [-0.080284970199, 0.247091731064, 0.0]
      n23: [-0.259807621135, 0.0, 0.0]
      n24: [-0.080284970199, -0.247091731064, 0.0]
      n25: [0.210188780767, -0.152711088137, 0.0]
      n2a: [0.259807621135, 0.0, 0.0]
      n2b: [0.080284970199, -0.247091731064, 0.0]
      n2c: [-0.210188780767, -0.152711088137, 0.0]
      n2d: [-0.210188780767, 0.152711088137, 0.0]
      n2e: [0.080284970199, 0.247091731064, 0.0]
  plate2:
    kind: free
    mass: 0.86
    nodes:
      n41: [0.210188780767, 0.152711088137, 0.0]
      n42: [-0.080284970199, 0.247091731064, 0.0]
      n43: [-0.259807621135, 0.0, 0.0]
      n44: [-0.080284970199, -0.247091731064, 0.0]
      n45: [0.210188780767, -0.152711088137, 0.0]
      n4a: [0.259807621135, 0.0, 0.0]
      n4b: [0.080284970199, -0.247091731064, 0.0]
      n4c: [-0.210188780767, -0.152711088137, 0.0]
      n4d: [-0.210188780767, 0.152711088137, 0.0]
      n4e: [0.080284970199, 0.247091731064, 0.0]
  plate3:
    kind: free
    mass: 0.86
    nodes:
      n61: [0.210188780767, 0.152711088137, 0.0]
      n62: [-0.080284970199, 0.247091731064, 0.0]
      n63: [-0.259807621135, 0.0, 0.0]
      n64: [-0.080284970199, -0.247091731064, 0.0]
      n65: [0.210188780767, -0.152711088137, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n04, n13], length: 1.0, mass: 0.18, stage: 1}
  b14: {ends: [n05, n14], length: 1.0, mass: 0.18, stage: 1}
  b15: {ends: [n01, n15], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1d], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b22: {ends: [n22, n1c], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b23: {ends: [n23, n1b], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b24: {ends: [n24, n1a], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b25: {ends: [n25, n1e], length: 1.0, mass: 0.18, zero_direction: down, stage: 2}
  b31: {ends: [n2b, n31], length: 1.0, mass: 0.18, stage: 3}
  b32: {ends: [n2c, n32], length: 1.0, mass: 0.18, stage: 3}
  b33: {ends: [n2d, n33], length: 1.0, mass: 0.18, stage: 3}
  b34: {ends: [n2e, n34], length: 1.0, mass: 0.18, stage: 3}
  b35: {ends: [n2a, n35], length: 1.0, mass: 0.18, stage: 3}
  b41: {ends: [n41, n3d], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b42: {ends: [n42, n3c], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b43: {ends: [n43, n3b], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b44: {ends: [n44, n3a], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b45: {ends: [n45, n3e], length: 1.0, mass: 0.18, zero_direction: down, stage: 4}
  b51: {ends: [n4b, n51], length: 1.0, mass: 0.18, stage: 5}
  b52: {ends: [n4c, n52], length: 1.0, mass: 0.18, stage: 5}
  b53: {ends: [n4d, n53], length: 1.0, mass: 0.18, stage: 5}
  b54: {ends: [n4e, n54], length: 1.0, mass: 0.18, stage: 5}
  b55: {ends: [n4a, n55], length: 1.0, mass: 0.18, stage: 5}
  b61: {ends: [n61, n5d], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b62: {ends: [n62, n5c], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b63: {ends: [n63, n5b], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b64: {ends: [n64, n5a], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
  b65: {ends: [n65, n5e], length: 1.0, mass: 0.18, zero_direction: down, stage: 6}
cables:
  a1_1: {route: [n02, n12, n24], law: tension, tension: 520.0, kind: active}
  a1_2: {route: [n03, n13, n23], law: tension, tension: 520.0, kind: active}
  a1_3: {route: [n04, n14, n22], law: tension, tension: 520.0, kind: active}
  a1_4: {route: [n05, n15, n21], law: tension, tension: 520.0, kind: active}
  a1_5: {route: [n01, n11, n25], law: tension, tension: 520.0, kind: active}
  p1_1: {route: [n03, n1b, n24], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_2: {route: [n04, n1c, n23], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_3: {route: [n05, n1d, n22], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_4: {route: [n01, n1e, n21], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p1_5: {route: [n02, n1a, n25], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s1: {route: [n11, n1e, n15, n1d, n14, n1c, n13, n1b, n12, n1a], closed: true, law: length, length: 3.3687392894671357, kind: saddle}
  a2_1: {route: [n2b, n32, n44], law: tension, tension: 520.0, kind: active}
  a2_2: {route: [n2c, n33, n43], law: tension, tension: 520.0, kind: active}
  a2_3: {route: [n2d, n34, n42], law: tension, tension: 520.0, kind: active}
  a2_4: {route: [n2e, n35, n41], law: tension, tension: 520.0, kind: active}
  a2_5: {route: [n2a, n31, n45], law: tension, tension: 520.0, kind: active}
  p2_1: {route: [n2c, n3b, n44], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_2: {route: [n2d, n3c, n43], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_3: {route: [n2e, n3d, n42], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_4: {route: [n2a, n3e, n41], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p2_5: {route: [n2b, n3a, n45], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s2: {route: [n31, n3e, n35, n3d, n34, n3c, n33, n3b, n32, n3a], closed: true, law: length, length: 3.3687392894669825, kind: saddle}
  a3_1: {route: [n4b, n52, n64], law: tension, tension: 520.0, kind: active}
  a3_2: {route: [n4c, n53, n63], law: tension, tension: 520.0, kind: active}
  a3_3: {route: [n4d, n54, n62], law: tension, tension: 520.0, kind: active}
  a3_4: {route: [n4e, n55, n61], law: tension, tension: 520.0, kind: active}
  a3_5: {route: [n4a, n51, n65], law: tension, tension: 520.0, kind: active}
  p3_1: {route: [n4c, n5b, n64], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_2: {route: [n4d, n5c, n63], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_3: {route: [n4e, n5d, n62], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_4: {route: [n4a, n5e, n61], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  p3_5: {route: [n4b, n5a, n65], law: tension, tension: 720.0, stiffness: 1800.0, kind: passive}
  s3: {route: [n51, n5e, n55, n5d, n54, n5c, n53, n5b, n52, n5a], closed: true, law: length, length: 3.368739289467452, kind: saddle}
inputs: [a1_1.tension, a1_2.tension, a1_3.tension, a1_4.tension, a1_5.tension, a2_1.tension, a2_2.tension, a2_3.tension, a2_4.tension, a2_5.tension, a3_1.tension, a3_2.tension, a3_3.tension, a3_4.tension, a3_5.tension]
actuation: rig
initial_guess:
  coordinates:
    plate1.z: 1.490094055448
    plate1.phi_z: -0.169854901918
    plate2.z: 2.9827993738
    plate2.phi_z: -0.34043826651
    plate3.z: 4.478070909905
    plate3.phi_z: -0.511750569285
  nodes:
    n11: [0.262991149227, 0.183316215922, 0.883949914484]
    n12: [0.255612816177, -0.193471620136, 0.883949914484]
    n13: [-0.105013740869, -0.302888253025, 0.883949914484]
    n14: [-0.32051487732, 0.006276384973, 0.883949914484]
    n15: [-0.093075347214, 0.306767272265, 0.883949914484]
    n1d: [-0.234244451442, 0.213192830483, 0.611425812215]
    n1c: [-0.275143946992, -0.156899504252, 0.611425812215]
    n1b: [0.064196140402, -0.310162056928, 0.611425812215]
    n1a: [0.314819343707, -0.03479118895, 0.611425812215]
    n1e: [0.130372914324, 0.288659919648, 0.611425812215]
    n31: [0.289236941525, 0.132498925048, 2.375964109389]
    n32: [0.215393096401, -0.234136258414, 2.375964109389]
    n33: [-0.156116687007, -0.277203090747, 2.375964109389]
    n34: [-0.311878515182, 0.062815326546, 2.375964109389]
    n35: [-0.036634835737, 0.316025097567, 2.375964109389]
    n3d: [-0.191267772189, 0.249786713615, 2.102414009552]
    n3c: [-0.29666627375, -0.104718121621, 2.102414009552]
    n3b: [0.007917931695, -0.314506072015, 2.102414009552]
    n3a: [0.301559824659, -0.089657320552, 2.102414009552]
    n3e: [0.178456289585, 0.259094800574, 2.102414009552]
    n51: [0.305956463897, 0.078016418126, 3.870550584557]
    n52: [0.16874376972, -0.266873489651, 3.870550584557]
    n53: [-0.20166707882, -0.242953305426, 3.870550584557]
    n54: [-0.293380878843, 0.116720089218, 3.870550584557]
    n55: [0.020347724046, 0.315090287733, 3.870550584557]
    n5d: [-0.142603808142, 0.278082889897, 3.596003277537]
    n5c: [-0.308539544685, -0.049691942159, 3.596003277537]
    n5b: [-0.048084117347, -0.308794199118, 3.596003277537]
    n5a: [0.278821925846, -0.141153368425, 3.596003277537]
    n5e: [0.220405544328, 0.221556619805, 3.596003277537]
