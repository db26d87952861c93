"""Issue 26's small cases: each exits with its code and one line that says what is wrong."""

from __future__ import annotations

import errno
import os

import pytest

from prismgen.cli.app import main
from prismgen.safeio import OutputPathError, atomic_write_text


def test_disk_full_names_the_file_and_keeps_the_old_one(tmp_path, monkeypatch):
    out = tmp_path / "r.json"
    out.write_text("old\n")

    def full(fd):  # noqa: ANN001
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    with pytest.raises(OutputPathError) as exc:
        atomic_write_text(out, "new\n", "--json")
    assert str(out) in str(exc.value) and "No space left on device" in str(exc.value)
    assert out.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json"]  # no temporary left


def test_disk_full_from_the_cli_exits_2_with_one_line(tmp_path, monkeypatch, capsys):
    def full(fd):  # noqa: ANN001
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", full)
    out = tmp_path / "r.json"
    assert main(["solve", "paper_triangular_2stage", "--json", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and str(out) in err and "No space left" in err


@pytest.mark.parametrize(
    "argv, code, needle",
    [
        (["solve", "paper_triangular_2stage", "--set", "a1.w_tension=1"], 2,
         "internal law selector; switch the law with --set a1.law=tension"),
        (["new", "prism", "--sides", "3", "--stages", "2", "--name", "x" * 10000, "-o", "{D}/n.yaml"],
         2, "at most 100"),
    ],
)  # fmt: skip
def test_messages(argv, code, needle, tmp_path, capsys):
    argv = [a.replace("{D}", str(tmp_path)) for a in argv]
    assert main(argv) == code
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and needle in err and len(err) < 400


def test_an_unterminated_quote_in_a_csv_is_refused(tmp_path, capsys):
    table = tmp_path / "q.csv"
    table.write_text('time,a1.length\n0,"1.67\n')
    out = tmp_path / "o.csv"
    assert main(["motion", "paper_triangular_2stage", "--inputs", str(table), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "q.csv:2: not valid CSV" in err and not out.exists()


@pytest.mark.parametrize(
    "stages",
    [
        1,
        # form-finding two stages on a 1 mm circle takes tens of seconds: in the slow step
        pytest.param(2, marks=pytest.mark.slow),
    ],
)
def test_new_prism_with_colliding_bars_exits_3(stages, tmp_path, capsys):
    """Converged but not a posture the robot can hold (bars through each other): 3, as the
    README's exit-code table says; nothing written without --force."""
    out = tmp_path / "n.yaml"
    code = main(
        ["new", "prism", "--sides", "3", "--stages", str(stages), "--radius", "0.001"]
        + ["-o", str(out)]
    )
    err = capsys.readouterr().err
    assert code == 3, err
    assert "does not stand" in err and not out.exists()
