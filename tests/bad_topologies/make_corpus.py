# ruff: noqa: E501
"""Regenerate (from the repo root: python tests/bad_topologies/make_corpus.py)
tests/bad_topologies/*.yaml from a base (the paper robot) plus one mistake each.

Each file's header says what the loader must report:
  # expect-field: <field path>        (or "none")
  # expect-message: <substring>
  # expect-column-of: <token>          (optional: column = where token starts on the error line)
and the offending line carries the marker "# <-- error".
"""

import pathlib

BASE = """name: paper_triangular_2stage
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
    length: 1.76
    kind: saddle
inputs: [a1.tension, a2.tension, a3.tension]
initial_guess:
  coordinates:
    plate.z: 1.6
    plate.phi_z: 0.45
  nodes:
    n11: [0.144, 0.050, 0.920]
"""
M = "  # <-- error"
A1 = "  a1: {route: [n02, n12, n22], law: tension, tension: 65.0, kind: active}"
B11 = "  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}"
P1 = "  p1: {route: [n03, n1b, n22], law: tension, tension: 90.0, stiffness: 1800.0, kind: passive}"
N01 = "      n01: [0.259808, 0.0, 0.0]"
INPUTS = "inputs: [a1.tension, a2.tension, a3.tension]"
BAR_END = "  b23: {ends: [n23, n1c], length: 1.0, mass: 0.18, stage: 2, zero_direction: down}"

# (file, what, [(old, new)], field, message, column_token)
CASES = [
    (
        "yaml_syntax_unclosed_flow.yaml",
        "a flow list that never closes",
        [(A1, "  a1: {route: [n02, n12, n22, law: tension, tension: 65.0, kind: active}" + M)],
        "none",
        "YAML syntax error",
        None,
    ),
    (
        "yaml_syntax_bad_indent.yaml",
        "a key indented wrongly",
        [("    kind: free\n    mass: 0.86", "    kind: free\n   mass: 0.86" + M)],
        "none",
        "YAML syntax error",
        None,
    ),
    (
        "yaml_two_documents.yaml",
        "two YAML documents in one file",
        [("initial_guess:", "---" + M + "\ninitial_guess:")],
        "none",
        "single document",
        None,
    ),
    (
        "top_level_list.yaml",
        "the file is a list, not a mapping",
        None,
        "none",
        "expected a mapping at the top level",
        None,
    ),
    (
        "unknown_top_key.yaml",
        "an unknown top-level key",
        [(INPUTS, INPUTS + "\ncolour: red" + M)],
        "colour",
        "unknown key 'colour'",
        "colour",
    ),
    (
        "unknown_bar_key.yaml",
        "a misspelt bar key",
        [(B11, "  b11: {ends: [n02, n11], lenght: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.lenght",
        "did you mean 'length'",
        "lenght",
    ),
    (
        "unknown_cable_key.yaml",
        "an unknown cable key",
        [
            (
                A1,
                "  a1: {route: [n02, n12, n22], law: tension, tension: 65.0, kind: active, pulley: yes}"
                + M,
            )
        ],
        "cables.a1.pulley",
        "unknown key 'pulley'",
        "pulley",
    ),
    (
        "unknown_body_key.yaml",
        "an unknown body key",
        [("    mass: 0.86", "    mass: 0.86\n    colour: blue" + M)],
        "bodies.plate.colour",
        "unknown key 'colour'",
        "colour",
    ),
    (
        "missing_name.yaml",
        "no name",
        [
            (
                "name: paper_triangular_2stage\ngravity: [0.0, 0.0, -9.80665]",
                "gravity: [0.0, 0.0, -9.80665]" + M,
            )
        ],
        "name",
        "missing required field 'name'",
        "gravity",
    ),
    (
        "missing_bar_length.yaml",
        "a bar without a length",
        [(B11, "  b11: {ends: [n02, n11], mass: 0.18, stage: 1}" + M)],
        "bars.b11.length",
        "missing required field 'length'",
        "{",
    ),
    (
        "missing_cable_law.yaml",
        "a cable without a law",
        [(A1, "  a1: {route: [n02, n12, n22], tension: 65.0, kind: active}" + M)],
        "cables.a1.law",
        "missing required field 'law'",
        "{",
    ),
    (
        "missing_body_kind.yaml",
        "a body without a kind",
        [("  plate:\n    kind: free\n    mass: 0.86", "  plate:\n    mass: 0.86" + M)],
        "bodies.plate.kind",
        "missing required field 'kind'",
        "mass",
    ),
    (
        "missing_law_value.yaml",
        "law spring without rest_length",
        [(P1, "  p1: {route: [n03, n1b, n22], law: spring, stiffness: 1800.0, kind: passive}" + M)],
        "cables.p1.rest_length",
        "law spring needs stiffness and rest_length",
        "{",
    ),
    (
        "wrong_type_length.yaml",
        "a bar length that is text",
        [(B11, "  b11: {ends: [n02, n11], length: one, mass: 0.18, stage: 1}" + M)],
        "bars.b11.length",
        "expected a number",
        "one",
    ),
    (
        "wrong_type_quoted_number.yaml",
        "a tension given as a quoted string",
        [(A1, '  a1: {route: [n02, n12, n22], law: tension, tension: "65.0", kind: active}' + M)],
        "cables.a1.tension",
        "expected a number",
        '"65.0"',
    ),
    (
        "wrong_type_route.yaml",
        "a route that is a single name",
        [(A1, "  a1: {route: n02, law: tension, tension: 65.0, kind: active}" + M)],
        "cables.a1.route",
        "expected a list of node names",
        "n02",
    ),
    (
        "wrong_type_closed.yaml",
        "closed given as a string",
        [("    closed: true", '    closed: "true"' + M)],
        "cables.s.closed",
        "expected true or false",
        '"true"',
    ),
    (
        "wrong_type_stage.yaml",
        "a fractional stage",
        [(B11, "  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1.5}" + M)],
        "bars.b11.stage",
        "expected an integer",
        "1.5",
    ),
    (
        "wrong_type_position.yaml",
        "a node position with two numbers",
        [(N01, "      n01: [0.259808, 0.0]" + M)],
        "bodies.base.nodes.n01",
        "expected 3 numbers",
        "[",
    ),
    (
        "wrong_type_gravity.yaml",
        "gravity given as one number",
        [("gravity: [0.0, 0.0, -9.80665]", "gravity: -9.81" + M)],
        "gravity",
        "expected a list [x, y, z]",
        "-9.81",
    ),
    (
        "wrong_type_bar.yaml",
        "a bar given as a list",
        [(B11, "  b11: [n02, n11]" + M)],
        "bars.b11",
        "expected a bar mapping",
        "[",
    ),
    (
        "wrong_type_ends.yaml",
        "a bar with three ends",
        [(B11, "  b11: {ends: [n02, n11, n12], length: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.ends",
        "expected 2 end nodes",
        "[",
    ),
    (
        "bad_joint.yaml",
        "an unknown joint kind",
        [
            (
                B11,
                "  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1, joints: [ball, free]}"
                + M,
            )
        ],
        "bars.b11.joints[0]",
        "'ball' is not one of universal, free",
        "ball",
    ),
    (
        "bad_zero_direction.yaml",
        "an unknown zero direction",
        [
            (
                B11,
                "  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1, zero_direction: sideways}"
                + M,
            )
        ],
        "bars.b11.zero_direction",
        "'sideways' is not one of up, down",
        "sideways",
    ),
    (
        "bad_law.yaml",
        "an unknown law",
        [(A1, "  a1: {route: [n02, n12, n22], law: elastic, tension: 65.0, kind: active}" + M)],
        "cables.a1.law",
        "'elastic' is not one of tension, spring, length",
        "elastic",
    ),
    (
        "bad_kind.yaml",
        "a body kind that is neither fixed nor free",
        [("    kind: fixed", "    kind: welded" + M)],
        "bodies.base.kind",
        "'welded' is not one of fixed, free",
        "welded",
    ),
    (
        "invalid_name.yaml",
        "a bar name that is not an identifier",
        [(B11, "  1b: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.1b",
        "not a valid name",
        "1b",
    ),
    (
        "bar_length_zero.yaml",
        "a bar of zero length",
        [(B11, "  b11: {ends: [n02, n11], length: 0.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.length",
        "must be > 0 m",
        "0.0",
    ),
    (
        "bar_length_negative.yaml",
        "a bar of negative length",
        [(B11, "  b11: {ends: [n02, n11], length: -1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.length",
        "must be > 0 m",
        "-1.0",
    ),
    (
        "bar_mass_negative.yaml",
        "a bar of negative mass",
        [(B11, "  b11: {ends: [n02, n11], length: 1.0, mass: -0.18, stage: 1}" + M)],
        "bars.b11.mass",
        "must be >= 0 kg",
        "-0.18",
    ),
    (
        "plate_mass_negative.yaml",
        "a plate of negative mass",
        [("    mass: 0.86", "    mass: -0.86" + M)],
        "bodies.plate.mass",
        "must be >= 0 kg",
        "-0.86",
    ),
    (
        "node_mass_negative.yaml",
        "a negative default node mass",
        [("  default: 0.1", "  default: -0.1" + M)],
        "node_masses.default",
        "must be >= 0 kg",
        "-0.1",
    ),
    (
        "stage_zero.yaml",
        "stage 0",
        [(B11, "  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 0}" + M)],
        "bars.b11.stage",
        "must be >= 1",
        "0}",
    ),
    (
        "stiffness_zero.yaml",
        "a spring of zero stiffness",
        [
            (
                P1,
                "  p1: {route: [n03, n1b, n22], law: tension, tension: 90.0, stiffness: 0.0, kind: passive}"
                + M,
            )
        ],
        "cables.p1.stiffness",
        "must be > 0 N/m",
        "0.0, kind",
    ),
    (
        "rest_length_negative.yaml",
        "a negative rest length",
        [
            (
                P1,
                "  p1: {route: [n03, n1b, n22], law: spring, stiffness: 1800.0, rest_length: -0.5, kind: passive}"
                + M,
            )
        ],
        "cables.p1.rest_length",
        "must be > 0 m",
        "-0.5",
    ),
    (
        "cable_length_zero.yaml",
        "a held length of zero",
        [("    length: 1.76", "    length: 0" + M)],
        "cables.s.length",
        "must be > 0 m",
        "0",
    ),
    (
        "tension_negative.yaml",
        "a negative tension",
        [(A1, "  a1: {route: [n02, n12, n22], law: tension, tension: -65.0, kind: active}" + M)],
        "cables.a1.tension",
        "must be >= 0 N",
        "-65.0",
    ),
    (
        "tension_nan.yaml",
        "a tension that is not a number",
        [(A1, "  a1: {route: [n02, n12, n22], law: tension, tension: .nan, kind: active}" + M)],
        "cables.a1.tension",
        "must be a finite number",
        ".nan",
    ),
    (
        "gravity_infinite.yaml",
        "infinite gravity",
        [("gravity: [0.0, 0.0, -9.80665]", "gravity: [0.0, 0.0, -.inf]" + M)],
        "gravity[2]",
        "must be a finite number",
        "-.inf",
    ),
    (
        "duplicate_bar_key.yaml",
        "the same bar name twice (YAML would silently keep the last)",
        [(BAR_END, BAR_END + "\n  b11: {ends: [n02, n11], length: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11",
        "duplicate key 'b11' (first given on line",
        "b11",
    ),
    (
        "duplicate_node_key.yaml",
        "the same node twice in one body",
        [(N01, N01 + "\n      n01: [0.3, 0.0, 0.0]" + M)],
        "bodies.base.nodes.n01",
        "duplicate key 'n01'",
        "n01",
    ),
    (
        "duplicate_node_across_bodies.yaml",
        "a node name used in two bodies",
        [
            (
                "      n23: [0.129904, -0.225, 0.0]",
                "      n23: [0.129904, -0.225, 0.0]\n      n01: [0.0, 0.0, 0.0]" + M,
            )
        ],
        "bodies.plate.nodes.n01",
        "name 'n01' is already used by node 'n01' of body 'base'",
        "n01",
    ),
    (
        "bar_cable_name_collision.yaml",
        "a cable with a bar's name",
        [(A1, A1 + "\n  b11: {route: [n01, n12], law: tension, tension: 1.0}" + M)],
        "cables.b11",
        "name 'b11' is already used by bar 'b11'",
        "b11",
    ),
    (
        "tip_name_collision.yaml",
        "a bar tip named like a cable",
        [(B11, "  b11: {ends: [n02, a2], length: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.ends[1]",
        "name 'a2' is already used by cable 'a2'",
        "a2",
    ),
    (
        "route_unknown_node.yaml",
        "a route through a node that does not exist",
        [(A1, "  a1: {route: [n02, n12, n29], law: tension, tension: 65.0, kind: active}" + M)],
        "cables.a1.route[2]",
        "unknown node 'n29'",
        "n29",
    ),
    (
        "route_repeat_back_to_back.yaml",
        "a node repeated back to back",
        [
            (
                A1,
                "  a1: {route: [n02, n12, n12, n22], law: tension, tension: 65.0, kind: active}"
                + M,
            )
        ],
        "cables.a1.route[2]",
        "repeated back to back",
        "n12, n22",
    ),
    (
        "route_too_short.yaml",
        "a route with one node",
        [(A1, "  a1: {route: [n02], law: tension, tension: 65.0, kind: active}" + M)],
        "cables.a1.route",
        "at least two nodes",
        "[",
    ),
    (
        "closed_route_repeats_first.yaml",
        "a closed route that repeats its first node at the end",
        [
            (
                "    route: [n11, n1c, n13, n1b, n12, n1a]",
                "    route: [n11, n1c, n13, n1b, n12, n1a, n11]" + M,
            )
        ],
        "cables.s.route[6]",
        "do not repeat it",
        "n11]",
    ),
    (
        "closed_route_two_nodes.yaml",
        "a closed route of two nodes",
        [("    route: [n11, n1c, n13, n1b, n12, n1a]", "    route: [n11, n1c]" + M)],
        "cables.s.route",
        "closed route needs at least three nodes",
        "[",
    ),
    (
        "route_zero_length_segment.yaml",
        "a route between two nodes at the same place",
        [
            (N01, N01 + "\n      n04: [0.259808, 0.0, 0.0]"),
            (A1, A1 + "\n  x1: {route: [n01, n04], law: tension, tension: 1.0}" + M),
        ],
        "cables.x1.route[1]",
        "zero length",
        "n04",
    ),
    (
        "bar_ends_same_node.yaml",
        "a bar from a node to itself",
        [(B11, "  b11: {ends: [n02, n02], length: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.ends[1]",
        "bar ends coincide: both ends are node 'n02'",
        "n02]",
    ),
    (
        "bar_ends_same_position.yaml",
        "a loop-closing bar between two base nodes at the same place",
        [
            (N01, N01 + "\n      n04: [0.259808, 0.0, 0.0]"),
            (
                BAR_END,
                BAR_END
                + "\n  b14: {ends: [n01, n04], joints: [universal, universal], length: 1.0}"
                + M,
            ),
        ],
        "bars.b14.ends[1]",
        "bar ends coincide: nodes 'n01' and 'n04' are at the same position",
        "n04",
    ),
    (
        "universal_end_unknown.yaml",
        "a universal end on a node that does not exist",
        [(B11, "  b11: {ends: [n09, n11], length: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.ends[0]",
        "neither a body node nor the free end of another bar",
        "n09",
    ),
    (
        "free_end_on_body_node.yaml",
        "a free end on a plate node",
        [(B11, "  b11: {ends: [n02, n21], length: 1.0, mass: 0.18, stage: 1}" + M)],
        "bars.b11.ends[1]",
        "free end 'n21' is a node of body 'plate'",
        "n21",
    ),
    (
        "tip_owned_twice.yaml",
        "two bars owning the same tip",
        [
            (
                "  b12: {ends: [n03, n12], length: 1.0, mass: 0.18, stage: 1}",
                "  b12: {ends: [n03, n11], length: 1.0, mass: 0.18, stage: 1}" + M,
            )
        ],
        "bars.b12.ends[1]",
        "already the free end of bar 'b11'",
        "n11",
    ),
    (
        "closure_bar_on_tip.yaml",
        "a [universal, universal] bar ending on a bar tip",
        [
            (
                BAR_END,
                BAR_END
                + "\n  b14: {ends: [n11, n01], joints: [universal, universal], length: 1.0}"
                + M,
            )
        ],
        "bars.b14.ends[0]",
        "'n11' is not a body node",
        "n11",
    ),
    (
        "bar_chain_cycle.yaml",
        "two bars rooted on each other's tips",
        [
            (
                BAR_END,
                BAR_END
                + "\n  b14: {ends: [n15, n14], length: 1.0}"
                + M
                + "\n  b15: {ends: [n14, n15], length: 1.0}",
            ),
            (A1, A1 + "\n  x1: {route: [n01, n14, n15], law: tension, tension: 1.0}"),
        ],
        "bars.b14",
        "in a circle",
        "b14",
    ),
    (
        "not_connected.yaml",
        "a plate held by nothing",
        [
            (
                "bars:",
                "  plate2:"
                + M
                + "\n    kind: free\n    nodes:\n      n31: [0.1, 0.0, 0.0]\n      n32: [-0.1, 0.0, 0.0]\nbars:",
            ),
            (A1, A1 + "\n  x1: {route: [n31, n32], law: tension, tension: 1.0}"),
        ],
        "bodies.plate2",
        "not connected to a fixed body",
        "plate2",
    ),
    (
        "untouched_body_node.yaml",
        "a base node no bar or cable uses",
        [(N01, N01 + "\n      n04: [0.0, 0.3, 0.0]" + M)],
        "bodies.base.nodes.n04",
        "not touched by any bar or cable",
        "n04",
    ),
    (
        "dangling_tip.yaml",
        "a bar whose tip nothing else touches",
        [(BAR_END, BAR_END + "\n  b14: {ends: [n01, n14], length: 1.0}" + M)],
        "bars.b14.ends[1]",
        "touched by no cable or other bar",
        "n14",
    ),
    (
        "no_fixed_body.yaml",
        "no fixed body",
        [("  base:\n    kind: fixed", "  base:" + M + "\n    kind: free")],
        "bodies",
        "no body has kind: fixed",
        "base",
    ),
    (
        "position_on_free_body.yaml",
        "a pose given for a free plate",
        [("    mass: 0.86", "    mass: 0.86\n    position: [0.0, 0.0, 1.6]" + M)],
        "bodies.plate.position",
        "only for fixed bodies",
        "position",
    ),
    (
        "empty_body_nodes.yaml",
        "a body without nodes",
        [("bars:", "  extra:\n    kind: fixed\n    nodes: {}" + M + "\nbars:")],
        "bodies.extra.nodes",
        "at least one node",
        "{}",
    ),
    (
        "input_unknown_cable.yaml",
        "an input naming a cable that does not exist",
        [(INPUTS, "inputs: [a1.tension, a9.tension, a3.tension]" + M)],
        "inputs[1]",
        "unknown cable 'a9'",
        "a9.tension",
    ),
    (
        "input_unknown_quantity.yaml",
        "an input naming an unknown quantity",
        [(INPUTS, "inputs: [a1.tension, a2.force, a3.tension]" + M)],
        "inputs[1]",
        "unknown quantity 'force'",
        "a2.force",
    ),
    (
        "input_malformed.yaml",
        "an input without a quantity",
        [(INPUTS, "inputs: [a1.tension, a2, a3.tension]" + M)],
        "inputs[1]",
        "must be 'cable.quantity'",
        "a2,",
    ),
    (
        "input_duplicate.yaml",
        "the same input twice",
        [(INPUTS, "inputs: [a1.tension, a2.tension, a1.tension]" + M)],
        "inputs[2]",
        "listed twice",
        "a1.tension]",
    ),
    (
        "initial_guess_unknown_coordinate.yaml",
        "a guess for a coordinate the model does not have",
        [("    plate.phi_z: 0.45", "    plate.zz: 0.45" + M)],
        "initial_guess.coordinates.plate.zz",
        "unknown coordinate 'plate.zz'",
        "plate.zz",
    ),
    (
        "initial_guess_body_node.yaml",
        "a node guess for a body node",
        [
            (
                "    n11: [0.144, 0.050, 0.920]",
                "    n11: [0.144, 0.050, 0.920]\n    n01: [0.3, 0.0, 0.0]" + M,
            )
        ],
        "initial_guess.nodes.n01",
        "bar free ends only",
        "n01",
    ),
    (
        "node_masses_unknown_node.yaml",
        "a mass for a node that does not exist",
        [("  default: 0.1", "  default: 0.1\n  n99: 0.2" + M)],
        "node_masses.n99",
        "unknown node 'n99'",
        "n99",
    ),
    (
        "yaml_alias.yaml",
        "YAML anchors and aliases (billion laughs)",
        [
            (
                INPUTS,
                "inputs: &laugh [a1.tension, a2.tension, a3.tension]\nmetadata: {a: *laugh}" + M,
            )
        ],
        "none",
        "aliases (*laugh) are not allowed",
        "*laugh",
    ),
    (
        "yaml_python_tag.yaml",
        "a python object tag",
        [("name: paper_triangular_2stage", "name: !!python/object/apply:os.system [echo hi]" + M)],
        "name",
        "tag 'tag:yaml.org,2002:python/object/apply:os.system' is not allowed",
        "!!python",
    ),
    (
        "yaml_custom_tag.yaml",
        "a custom tag",
        [("    mass: 0.86", "    mass: !kg 0.86" + M)],
        "bodies.plate.mass",
        "tag '!kg' is not allowed",
        "!kg",
    ),
    (
        "yaml_timestamp.yaml",
        "an unquoted date in metadata",
        [(INPUTS, INPUTS + "\nmetadata:\n  source: 2023-04-01" + M)],
        "metadata.source",
        "a date/time is not allowed here",
        "2023",
    ),
    (
        "yaml_merge_key.yaml",
        "a YAML merge key",
        [(B11, "  b11: {<<: {length: 1.0}, ends: [n02, n11], mass: 0.18, stage: 1}" + M)],
        "bars.b11",
        "merge keys (<<) are not allowed",
        "<<",
    ),
]


def main() -> None:
    out = pathlib.Path("tests/bad_topologies")
    for fname, what, edits, field, message, col in CASES:
        if edits is None:
            text = "- name: a list" + M + "\n- is not a topology\n"
        else:
            text = BASE
            for old, new in edits:
                assert text.count(old) == 1, (fname, old)
                text = text.replace(old, new)
        header = [
            f"# Bad topology: {what}.",
            f"# expect-field: {field}",
            f"# expect-message: {message}",
        ]
        if col:
            header.append(f"# expect-column-of: {col}")
        (out / fname).write_text("\n".join(header) + "\n" + text)
    print(len(CASES), "files")


main()
