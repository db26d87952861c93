"""Form-finding: stable, collision-free postures from poor guesses, on a node model built from the
statics core.
"""
