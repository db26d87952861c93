"""Each example runs (as a user would run it) and writes its files."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

EXAMPLES = {
    "design_prism.py": (
        [],
        [
            "square_two_stage.yaml",
            "posture.png",
            "topology.png",
            "robot.glb",
            "robot.stl",
            "result.json",
        ],
    ),
    "ik_circle.py": (["--points", "8"], ["ik_circle.csv", "ik_circle.png"]),
    "workspace_map.py": (["--steps", "5"], ["workspace.csv", "workspace.png"]),
}


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_example_runs(name, tmp_path):
    extra, outputs = EXAMPLES[name]
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.run(
        [sys.executable, str(ROOT / "examples" / name), "--out", str(tmp_path), *extra],
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
        cwd=tmp_path,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for out in outputs:
        path = tmp_path / out
        assert path.exists() and path.stat().st_size > 500, out
    if name == "design_prism.py":
        import json

        data = json.loads((tmp_path / "result.json").read_text())
        assert data["converged"] and "clearance" in data
        assert data["clearance"]["closest"]["kind"] in ("bar-bar", "bar-wire")
