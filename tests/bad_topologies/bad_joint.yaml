# Bad topology: an unknown joint kind.
# expect-field: bars.b11.joints[0]
# expect-message: 'hinge' is not one of universal, ball, free
# expect-column-of: hinge
name: paper_triangular_2stage
gravity: [0.0, 0.0, -9.80665]
node_masses:
  default: 0.1
bodies:
  base:
    kind: fixed
    nodes:
      n01: [0.259808, 0.0, 0.0]
      n02: [-0.129904, -0.225, 0.0]
      n03: [-0.129904, 0.225, 0.0]
  plate:
    kind: free
    mass: 0.86
    nodes:
      n21: [0.129904, 0.225, 0.0]
      n22: [-0.259808, 0.0, 0.0]
      n23: [0.129904, -0.225, 0.0]
bars:
  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1, joints: [hinge, free]}  # <-- error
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
    length: 1.76
    kind: saddle
inputs: [a1.tension, a2.tension, a3.tension]
initial_guess:
  coordinates:
    plate.z: 1.6
    plate.phi_z: 0.45
  nodes:
    n11: [0.144, 0.050, 0.920]
