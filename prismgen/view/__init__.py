"""`prismgen view`: the robot live in a web browser (the `view` extra, viser).

`state.py` holds what the viewer knows and does, without a browser: the inputs, the warm
re-solves, inverse kinematics for a dragged plate, the playback frames and the Save writers
(`ViewState`, `Playback`). `scene.py` turns a posture into what is drawn (meshes, coloured
cable segments, the tension colour scale). `server.py` is the thin viser layer: it draws the
scene and wires the sliders, buttons and the plate's handle to the state. The physics stays
in prismgen (`Robot.solve`, `Robot.ik`, prismgen.sim); nothing here computes an equilibrium.
"""
