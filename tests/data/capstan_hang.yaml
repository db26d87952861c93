name: capstan_hang
metadata:
  notes: >-
    A plate of 3 kg hanging from three wires, each led over a fixed guide above it down to
    a motor (a counterweight) on the ground: the capstan's closed form (tests/test_friction.py).
gravity: [0.0, 0.0, -9.80665]
bodies:
  base:
    kind: fixed
    nodes:
      g1: [0.52, 0.0, 0.0]
      g2: [-0.26, 0.4503332099679081, 0.0]
      g3: [-0.26, -0.4503332099679081, 0.0]
      q1: [0.5, 0.0, 2.0]
      q2: [-0.25, 0.4330127018922193, 2.0]
      q3: [-0.25, -0.4330127018922193, 2.0]
  plate:
    kind: free
    mass: 3.0
    nodes:
      c1: [0.5, 0.0, 0.0]
      c2: [-0.25, 0.4330127018922193, 0.0]
      c3: [-0.25, -0.4330127018922193, 0.0]
cables:
  w1: {route: [g1, q1, c1], law: tension, tension: 9.80665}
  w2: {route: [g2, q2, c2], law: tension, tension: 9.80665}
  w3: {route: [g3, q3, c3], law: tension, tension: 9.80665}
inputs: [w1.tension, w2.tension, w3.tension]
initial_guess:
  coordinates:
    plate.z: 1.0
