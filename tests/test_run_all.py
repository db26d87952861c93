"""benchmarks/run_all.py regenerates results with a stamp, and benchmarks print verdicts.

One cheap job (the viewer's benchmark, --quick) runs into a temporary folder: its .txt and
.json carry the stamp (commit, UTC date, load average, CPU count) and it prints its target
with `met` or `MISSED`, for NumPy with its default threads and with one. Nothing is written
to benchmarks/results/.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "benchmarks"
sys.path.insert(0, str(BENCH))
import common  # noqa: E402
import run_all  # noqa: E402

VERDICT = re.compile(r"\s(met|MISSED)$")


def _results_snapshot() -> dict[str, int]:
    return {
        str(p.relative_to(BENCH)): p.stat().st_mtime_ns
        for p in (BENCH / "results").rglob("*")
        if p.is_file()
    }


def test_run_all_quick_view_is_stamped(tmp_path):
    before = _results_snapshot()
    run = subprocess.run(
        [sys.executable, str(BENCH / "run_all.py"), "--quick", "--only", "view"]
        + ["--out", str(tmp_path), "--quiet"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=240,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    text = (tmp_path / "bench_view.txt").read_text()
    stamp = text.splitlines()[0]
    assert stamp.startswith("# run_all.py --quick, job view ")
    commit, dirty = run_all.git_commit()
    assert f"commit {commit}" in stamp
    assert re.search(r"; \d{4}-\d\d-\d\d \d\d:\d\d:\d\d UTC;", stamp)
    assert re.search(r"load average \d+\.\d\d \d+\.\d\d \d+\.\d\d at start", stamp)
    assert re.search(r"; \d+ CPUs;", stamp) and "exit 0" in stamp
    verdicts = [ln for ln in text.splitlines() if VERDICT.search(ln)]
    assert any(common.DEFAULT in ln for ln in verdicts), text
    assert any(common.ONE in ln for ln in verdicts), text  # the re-executed benchmark
    assert re.search(r"^targets: \d+ met, \d+ MISSED", text, re.M)
    data = json.loads((tmp_path / "bench_view.json").read_text())
    assert data["run_all"]["commit"] == commit and data["run_all"]["cpu_count"] >= 1
    assert len(data["run_all"]["load_average_start"]) == 3
    assert data["run_all"]["date_utc"] == re.search(r"(\d{4}-[\d-]+ [\d:]+) UTC", stamp)[1]
    assert data["other_threads"]["threads"] != data["threads"]
    assert {v["verdict"] for v in data["verdicts"]} <= {"met", "MISSED"}
    assert _results_snapshot() == before


def test_every_results_file_has_a_job():
    """Each file in benchmarks/results/ is written by a run_all job (hand-written READMEs
    aside: sweep_families/README.md is written by the sweep job)."""
    written = {name for job in run_all.JOBS for name in job.outputs}
    present = {
        str(p.relative_to(BENCH / "results")) for p in (BENCH / "results").rglob("*") if p.is_file()
    }
    assert present <= written, sorted(present - written)


@pytest.mark.parametrize(
    ("value", "target", "at_least", "verdict"),
    [
        (0.2, 0.25, False, "met"),
        (0.25, 0.25, False, "met"),
        (0.3, 0.25, False, "MISSED"),
        (float("nan"), 0.25, False, "MISSED"),
        (25.0, 20.0, True, "met"),
        (14.0, 20.0, True, "MISSED"),
        (True, True, False, "met"),
        (False, True, False, "MISSED"),
    ],
)
def test_target_line(value, target, at_least, verdict):
    line = common.target_line("case", value, target, "ms", at_least=at_least)
    assert line.endswith(" " + verdict)
    assert common.VERDICTS[-1]["verdict"] == verdict
    assert ("target >=" in line) == at_least or isinstance(target, bool)


def test_target_line_unmeasured():
    line = common.target_line("case", None, 0.1, "ms", unmeasured="not measured (--quick)")
    assert line.endswith("not measured (--quick)") and not VERDICT.search(line)
    assert "1 not measured" in common.verdict_summary([common.VERDICTS[-1]])
