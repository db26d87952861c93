"""Regenerate benchmarks/results/: every benchmark run, each file it writes stamped.

    python benchmarks/run_all.py                    # everything (hours: see --list)
    python benchmarks/run_all.py --list             # the jobs, their files and durations
    python benchmarks/run_all.py --only view --quick --out /tmp/results

Each job runs one benchmark in its own process; what it prints goes to its .txt file (and to
this terminal), and a JSON file it writes gets a "run_all" key. Both carry the stamp: the git
commit (and whether the work tree differed from it, benchmarks/results/ aside), the date in
UTC, the load average (1, 5, 15 min; os.getloadavg) at the job's start and end, the CPU
count, the job's exit status and duration. A job that fails still writes its files, its
stamp saying so; run_all then exits 1. Jobs run one after another: the machine is shared.

NumPy's threads: each benchmark that times NumPy re-executes itself in a subprocess with
the other thread setting (benchmarks/common.py: default threads, and OMP_NUM_THREADS,
OPENBLAS_NUM_THREADS, MKL_NUM_THREADS = 1 set before NumPy is imported), so run_all runs
each once. --quick passes each benchmark its own --quick (fewer repeats, smaller cases).
"""

from __future__ import annotations

import argparse
import datetime
import filecmp
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

BENCH = Path(__file__).resolve().parent
ROOT = BENCH.parent
RESULTS = BENCH / "results"
sys.path.insert(0, str(BENCH))
from common import target_line, verdict_summary  # noqa: E402

SIDES = tuple(range(3, 13))
STAGES = tuple(range(1, 7))


def _members(pattern: str, pairs) -> list[str]:  # noqa: ANN001
    return [a for p, ll in pairs for a in ("--only", f"{pattern}:{p}:{ll}")]


@dataclass(frozen=True)
class Job:
    """One benchmark run: its script, the arguments it always gets ("{out}" is the output
    folder) and those of a full or a --quick run, the files it writes (the first is what it
    prints), and about how long a full run takes."""

    name: str
    script: str
    always: tuple[str, ...]
    args: tuple[str, ...]
    quick_args: tuple[str, ...]
    outputs: tuple[str, ...]
    minutes: float
    what: str
    runner: Callable[[Job, Path, bool], int] | None = field(default=None, compare=False)


def _sweep_runner(job: Job, out: Path, quick: bool) -> int:
    return run_sweeps(out, quick)


JOBS: tuple[Job, ...] = (
    Job(
        "solver",
        "bench_solver.py",
        (),
        (),
        ("--quick",),
        ("bench_solver.txt",),
        6,
        "warm and cold solves, IK motion, batch: NumPy, kernels, scipy baselines",
    ),
    Job(
        "batch",
        "bench_batch.py",
        ("--json", "{out}/bench_batch.json"),
        (),
        ("--quick",),
        ("bench_batch.txt", "bench_batch.json"),
        6,
        "servo sweep NumPy vs kernels, warm and certified solves, kernel compile times",
    ),
    Job(
        "codegen",
        "bench_codegen.py",
        (),
        (),
        ("--quick",),
        ("bench_codegen.txt",),
        4,
        "generation time and size of every shipped module, evaluation times",
    ),
    Job(
        "view",
        "bench_view.py",
        ("--json", "{out}/bench_view.json"),
        (),
        ("--quick",),
        ("bench_view.txt", "bench_view.json"),
        0.5,
        "the viewer's slider to equilibrium",
    ),
    Job(
        "scaling",
        "bench_scaling.py",
        (),
        (),
        tuple(_members("paper", [(3, 1)]) + _members("snelson", [(3, 1)])),
        ("bench_scaling.txt",),
        300,
        "all 120 family members, generated and checked by the runtime",
    ),
    Job(
        "scaling_formfind",
        "bench_scaling.py",
        ("--no-runtime",),
        (),
        tuple(_members("paper", [(3, 1)])),
        ("bench_scaling_formfind.txt",),
        45,
        "all 120 members form-found, re-checked in the node model (no code generated)",
    ),
    Job(
        "scaling_snelson",
        "bench_scaling.py",
        (),
        tuple(_members("snelson", [(p, ll) for p in SIDES for ll in STAGES])),
        tuple(_members("snelson", [(3, 1), (4, 1)])),
        ("bench_scaling_snelson.txt",),
        8,
        "the 60 snelson members by the runtime",
    ),
    Job(
        "scaling_paper_wide",
        "bench_scaling.py",
        (),
        tuple(_members("paper", [(p, ll) for p in (8, 10, 12, 9, 11) for ll in (1, 2)])),
        tuple(_members("paper", [(8, 1)])),
        ("bench_scaling_paper_wide.txt",),
        14,
        "paper P 8-12, L 1-2 by the runtime",
    ),
    Job(
        "scaling_paper_l3",
        "bench_scaling.py",
        (),
        tuple(_members("paper", [(12, 3), (8, 3), (7, 3)])),
        tuple(_members("paper", [(3, 2)])),
        ("bench_scaling_paper_l3.txt",),
        3,
        "paper P 7, 8, 12 at L 3 by the runtime",
    ),
    Job(
        "friction_band",
        "friction_band_study.py",
        ("--out", "{out}"),
        (),
        ("--quick",),
        (
            "friction_band_study.txt",
            "friction_band_study.json",
            "friction_band_study.csv",
            "friction_band_study.png",
        ),
        2,
        "the paper robot's friction band over a mu grid, both models (issue 22)",
    ),
    Job(
        "sweep",
        "dask_localcluster.py",
        (),
        (),
        (),
        (
            "sweep_families/README.md",
            "sweep_families/designs.csv",
            "sweep_families/pareto.png",
            "sweep_families/sweep_local.json",
            "sweep_families/sweep_dask.json",
        ),
        35,
        "examples/sweep_families.yaml in local processes and on a Dask LocalCluster "
        "(--quick: examples/sweep_small.yaml)",
        _sweep_runner,
    ),
)


# ------------------------------------------------------------------------------ the stamp
def git_commit() -> tuple[str, bool]:
    """HEAD's commit, and whether tracked files (benchmarks/results/ aside) differ from it."""

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", *args], cwd=ROOT, capture_output=True, text=True, check=True
        ).stdout.strip()

    try:
        head = git("rev-parse", "HEAD")
        dirty = git(
            "status", "--porcelain", "--untracked-files=no", "--", ".", ":!benchmarks/results"
        )
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)", False
    return head, bool(dirty)


def load_average() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


@dataclass
class Stamp:
    """What every output of a job carries."""

    job: str
    command: str
    commit: str
    dirty: bool
    quick: bool
    started_utc: str = ""
    load_start: str = ""
    load_end: str = ""
    cpus: int = field(default_factory=lambda: os.cpu_count() or 0)
    exit_status: int | None = None
    seconds: float = 0.0

    def text(self) -> str:
        return (
            f"# run_all.py{' --quick' if self.quick else ''}, job {self.job} "
            f"({self.command}): commit {self.commit}"
            f"{' (with uncommitted changes)' if self.dirty else ''}; {self.started_utc} UTC; "
            f"load average {self.load_start} at start, {self.load_end} at end (1, 5, 15 min); "
            f"{self.cpus} CPUs; exit {self.exit_status}; {self.seconds:.0f} s"
        )

    def as_dict(self) -> dict:
        return {
            "job": self.job,
            "command": self.command,
            "commit": self.commit,
            "uncommitted_changes": self.dirty,
            "quick": self.quick,
            "date_utc": self.started_utc,
            "load_average_start": [float(v) for v in self.load_start.split()],
            "load_average_end": [float(v) for v in self.load_end.split()],
            "cpu_count": self.cpus,
            "exit_status": self.exit_status,
            "seconds": round(self.seconds, 1),
        }


def stamp_outputs(job: Job, out: Path, stamp: Stamp, printed: str | None) -> None:
    """The printed report with the stamp on top; a "run_all" key in each JSON output."""
    for i, name in enumerate(job.outputs):
        path = out / name
        if i == 0 and printed is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            _replace(path, stamp.text() + "\n" + printed)
        elif path.suffix == ".json" and path.exists():
            data = json.loads(path.read_text())
            data["run_all"] = stamp.as_dict()
            _replace(path, json.dumps(data, indent=1) + "\n")


def _replace(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


# ------------------------------------------------------------------------------ running
def job_env(extra: dict[str, str] | None = None) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), *filter(None, [env.get("PYTHONPATH")])])
    env["PYTHONUNBUFFERED"] = "1"
    env.update(extra or {})
    return env


def run_streamed(argv: list[str], env: dict[str, str], echo: bool) -> tuple[int, str]:
    """Run argv; its stdout (stderr to ours) as it comes, echoed with `echo`."""
    lines = []
    with subprocess.Popen(
        argv, cwd=ROOT, env=env, stdout=subprocess.PIPE, text=True, bufsize=1
    ) as proc:
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(line)
            if echo:
                sys.stdout.write(line)
                sys.stdout.flush()
    return proc.returncode, "".join(lines)


def _command_text(script: str, args: tuple[str, ...]) -> str:
    """The command as typed, a long run of --only members shortened to its ends."""
    only = [a for a in args[1::2] if a.count(":") == 2]
    if len(only) > 4:
        rest = [a for a in args if a != "--only" and a not in only]
        args = (*rest, f"--only {only[0]} ... --only {only[-1]} ({len(only)} members)")
    return " ".join(["python", f"benchmarks/{script}", *args])


def run_job(job: Job, out: Path, quick: bool, commit: tuple[str, bool], echo: bool) -> int:
    """Run one job into `out` and stamp its files; returns its exit status."""
    shown = os.path.relpath(out, ROOT) if out.is_relative_to(ROOT) else str(out)
    args = job.always + (job.quick_args if quick else job.args)
    args = tuple(a.replace("{out}", shown) for a in args)
    command = _command_text(job.script, args)
    if job.runner is not None:
        spec = sweep_spec(quick).relative_to(ROOT)
        command = f"prismgen sweep {spec} --workers 2, then dask_localcluster.py {spec}"
    stamp = Stamp(job.name, command, *commit, quick)
    stamp.started_utc = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M:%S")
    stamp.load_start = load_average()
    t0 = time.perf_counter()
    if job.runner is not None:
        rc, printed = job.runner(job, out, quick), None
    else:
        rc, printed = run_streamed(
            [sys.executable, str(BENCH / job.script), *args], job_env(), echo
        )
    stamp.seconds = time.perf_counter() - t0
    stamp.load_end = load_average()
    stamp.exit_status = rc
    stamp_outputs(job, out, stamp, printed)
    if job.runner is not None:  # the sweep's stamp: its own file beside the outputs
        readme = out / job.outputs[0]
        _replace(readme, stamp.text() + "\n\n" + readme.read_text())
    return rc


# ------------------------------------------------------------------------------ the sweep job
def sweep_spec(quick: bool) -> Path:
    return ROOT / "examples" / ("sweep_small.yaml" if quick else "sweep_families.yaml")


def run_sweeps(out: Path, quick: bool) -> int:
    """The sweep spec in 2 local processes and on a LocalCluster (2 x 1 thread), each with an
    empty cache; designs.csv, pareto.png and both sweep.json into out/sweep_families/, and
    its README.md (the figures of this run)."""
    spec = sweep_spec(quick)
    dest = out / "sweep_families"
    dest.mkdir(parents=True, exist_ok=True)
    runs = {
        "local": ["-m", "prismgen.cli.app", "sweep", str(spec), "-o", "{dir}", "--workers", "2"],
        "dask": [str(BENCH / "dask_localcluster.py"), str(spec), "{dir}"],
    }
    summaries, rc = {}, 0
    with tempfile.TemporaryDirectory(prefix="prismgen_run_all_sweep_") as tmp:
        for name, argv in runs.items():
            folder = Path(tmp) / f"sweep_{name}"
            cache = Path(tmp) / f"cache_{name}"  # every module generated
            env = job_env({"PRISMGEN_CACHE_DIR": str(cache), "PRISMGEN_CODEGEN_DIR": str(cache)})
            argv = [sys.executable, *(a.replace("{dir}", str(folder)) for a in argv)]
            code = subprocess.run(argv, cwd=ROOT, env=env).returncode
            rc = rc or code
            summaries[name] = json.loads((folder / "sweep.json").read_text())
            summaries[name]["task_seconds"] = _task_seconds(folder)
            shutil.copyfile(folder / "sweep.json", dest / f"sweep_{name}.json")
        local, dask = Path(tmp) / "sweep_local", Path(tmp) / "sweep_dask"
        same = filecmp.cmp(local / "designs.csv", dask / "designs.csv", shallow=False)
        shutil.copyfile(local / "designs.csv", dest / "designs.csv")
        if (local / "pareto.png").exists():
            shutil.copyfile(local / "pareto.png", dest / "pareto.png")
        single = _single_point_designs(local / "designs.csv")
    (dest / "README.md").write_text(_sweep_readme(spec, summaries, same, single))
    return rc or (0 if same else 1)


def _task_seconds(folder: Path) -> dict[str, float]:
    """Seconds spent in the tasks, by phase, summed over DIR/designs/*.json."""
    total: dict[str, float] = {}
    for path in sorted((folder / "designs").glob("*.json")):
        for key, value in json.loads(path.read_text()).get("seconds", {}).items():
            total[key] = total.get(key, 0.0) + float(value)
    return total


def _single_point_designs(csv_path: Path) -> int:
    import csv

    with csv_path.open() as f:
        return sum(r.get("workspace_points") == "1" for r in csv.DictReader(f))


def _sweep_readme(spec: Path, runs: dict[str, dict], same: bool, single: int) -> str:
    rows = []
    for name, label in (("local", "local processes (2)"), ("dask", "Dask LocalCluster (2 x 1)")):
        s = runs[name]
        t = s["task_seconds"]
        phases = " / ".join(f"{v:.0f}" for k, v in t.items() if k != "total_s")
        rows.append(
            f"| {label} | {s['seconds']:.0f} s | {s['designs_per_s'] or 0:.2f} | "
            f"{t.get('total_s', 0.0):.0f} s ({phases}) |"
        )
    phase_names = " / ".join(
        k.removesuffix("_s") for k in runs["local"]["task_seconds"] if k != "total_s"
    )
    s = runs["local"]
    return (
        f"# {spec.relative_to(ROOT)}, run by benchmarks/run_all.py\n\n"
        f"{s['designs']} designs ({s['converged']} converged, {s['stable']} stable, "
        f"{s['failed']} failed), on this machine, each run alone, each with an empty cache "
        "(every module generated):\n\n"
        f"    prismgen sweep {spec.relative_to(ROOT)} -o sweep_local --workers 2\n"
        f"    python benchmarks/dask_localcluster.py {spec.relative_to(ROOT)} sweep_dask"
        "   # distributed.LocalCluster, 2 worker processes x 1 thread\n\n"
        f"| run | wall | designs/s | time in the tasks ({phase_names}) |\n"
        "|---|---|---|---|\n"
        + "\n".join(rows)
        + "\n\n"
        + target_line("designs.csv of the two runs byte-identical", same, True)
        + "\n"
        + verdict_summary()
        + "\n\nThis folder holds the local run's `designs.csv` and `pareto.png` and both runs' "
        f"`sweep.json` (as sweep_local.json and sweep_dask.json). The workspace maps solved "
        f"{s['workspace_equilibria']} servo configurations; {single} designs reach no servo "
        "configuration but their own (`workspace_points` 1).\n"
    )


# ------------------------------------------------------------------------------ main
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="each benchmark's --quick (small, fast)")
    ap.add_argument("--out", type=Path, default=RESULTS, help="output folder (default: results/)")
    ap.add_argument("--only", action="append", default=[], metavar="NAME", help="these jobs only")
    ap.add_argument("--skip", action="append", default=[], metavar="NAME", help="not these jobs")
    ap.add_argument("--list", action="store_true", help="list the jobs and exit")
    ap.add_argument("--quiet", action="store_true", help="do not echo the benchmarks' output")
    args = ap.parse_args(argv)
    names = [j.name for j in JOBS]
    unknown = [n for n in args.only + args.skip if n not in names]
    if unknown:
        ap.error(f"unknown job {', '.join(unknown)} (jobs: {', '.join(names)})")
    if args.list:
        for j in JOBS:
            print(f"{j.name:<20} ~{j.minutes:g} min  {', '.join(j.outputs)}\n{'':<20} {j.what}")
        print(f"total ~{sum(j.minutes for j in JOBS):g} min")
        return 0
    jobs = [j for j in JOBS if (not args.only or j.name in args.only) and j.name not in args.skip]
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    commit = git_commit()
    print(
        f"run_all: {len(jobs)} job(s) into {out}, commit {commit[0]}"
        f"{' (with uncommitted changes)' if commit[1] else ''}, "
        f"about {sum(j.minutes for j in jobs) / (10 if args.quick else 1):.0f} min",
        flush=True,
    )
    results = []
    for job in jobs:
        print(f"== {job.name}: {job.what}", flush=True)
        t0 = time.perf_counter()
        rc = run_job(job, out, args.quick, commit, echo=not args.quiet)
        summary = _summary_line(out / job.outputs[0])
        results.append((job.name, rc, time.perf_counter() - t0, summary))
    print("\nrun_all summary:")
    for name, rc, seconds, summary in results:
        print(f"  {name:<20} exit {rc}  {seconds:6.0f} s  {summary}")
    return 0 if all(rc == 0 for _, rc, _, _ in results) else 1


def _summary_line(path: Path) -> str:
    """The benchmark's own verdict summary (its last "targets:" line), if it printed one."""
    if not path.exists():
        return ""
    lines = [ln for ln in path.read_text().splitlines() if ln.startswith("targets:")]
    return lines[-1] if lines else ""


if __name__ == "__main__":
    sys.exit(main())
