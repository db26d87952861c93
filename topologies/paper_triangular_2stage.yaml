# The paper's robot: Yeshmukhametov & Koganezawa, "A Simplified Kinematics and
# Kinetics Formulation for Prismatic Tensegrity Robots", Robotics 2023, 12, 56.
# Topology from Section 2 / Figure 3 / Eqs. 3-23, parameters from Table 1.
# Conventions (docs/formulation.md): right-handed rotations; base nodes at
# angles 0, -120, +120 deg so that Table 2's base rows come out as printed;
# plate nodes at +60, 180, -60 deg in the plate frame (Eq. 5's rp_i with the
# sign that Eq. 2's transposed z-rotation gives them).
name: paper_triangular_2stage
metadata:
  source: "Yeshmukhametov & Koganezawa, Robotics 2023, 12, 56: Figure 3, Eqs. 3-23, Table 1"
  notes: >-
    The cables' laws are the paper's model (Section 3.2: constant 65 N and 90 N tensions);
    the file's actuation is the rig's (actives held at their lengths there, passives springs
    of k_p = 1800 N/m); --actuation tension solves the paper's model.
    The saddle length l_s is not printed in the paper; 1.758 m is the saddle route length of
    Table 2's simulated posture (n1b read as x = -135 mm); see docs/reference.md.
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.2598076211, 0.0, 0.0]
      n02: [-0.1299038106, -0.225, 0.0]
      n03: [-0.1299038106, 0.225, 0.0]
  plate:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.1299038106, 0.225, 0.0]
      n22: [-0.2598076211, 0.0, 0.0]
      n23: [0.1299038106, -0.225, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}
  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}
  b13: {ends: [n01, n13], length: 1.0, mass: 0.18, stage: 1}
  b21: {ends: [n21, n1b], length: 1.0, mass: 0.18, stage: 2, zero_direction: down}
  b22: {ends: [n22, n1a], length: 1.0, mass: 0.18, stage: 2, zero_direction: down}
  b23: {ends: [n23, n1c], length: 1.0, mass: 0.18, stage: 2, zero_direction: down}
cables:
  a1: {route: [n02, n12, n22], law: tension, tension: 65.0, kind: active}
  a2: {route: [n03, n13, n21], law: tension, tension: 65.0, kind: active}
  a3: {route: [n01, n11, n23], law: tension, tension: 65.0, kind: active}
  p1: {route: [n03, n1b, n22], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p2: {route: [n01, n1c, n21], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  p3: {route: [n02, n1a, n23], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}
  s:
    route: [n11, n1c, n13, n1b, n12, n1a]
    closed: true
    law: length
    length: 1.758
    kind: saddle
inputs: [a1.tension, a2.tension, a3.tension]
# How the robot is driven: as the rig drives it (servos hold the active wires' lengths, the
# passive wires are springs of k_p = 1800 N/m), at the posture of the tensions above. The
# paper's own model, every wire tension-controlled (Section 3.2, Table 2's simulation), is
# --actuation tension; the reference report uses both.
actuation: rig
initial_guess:
  coordinates:
    plate.z: 1.6
    plate.phi_z: 0.45
  # Table 2 (simulation column), with n1b's x read as -135 mm (3-fold symmetry).
  nodes:
    n11: [0.144, 0.050, 0.920]
    n12: [-0.050, -0.150, 0.920]
    n13: [-0.130, 0.110, 0.910]
    n1a: [0.125, -0.070, 0.673]
    n1b: [-0.135, -0.070, 0.662]
    n1c: [-0.014, 0.150, 0.671]
