"""`prismgen examples DIR`: the shipped examples copied out, never over a file unasked."""

from __future__ import annotations

from pathlib import Path

from prismgen.cli.app import main

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted(p.name for p in (ROOT / "examples").iterdir() if p.is_file())


def test_copies_every_example(tmp_path, capsys):
    out = tmp_path / "new" / "examples"
    assert main(["examples", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == SHIPPED
    for name in SHIPPED:
        assert (out / name).read_bytes() == (ROOT / "examples" / name).read_bytes()
    assert "sweep_small.yaml" in capsys.readouterr().out


def test_refuses_to_replace_a_file_unless_forced(tmp_path, capsys):
    (tmp_path / "sweep_small.yaml").write_text("mine\n")
    assert main(["examples", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "sweep_small.yaml" in err and "--force" in err and "Traceback" not in err
    assert (tmp_path / "sweep_small.yaml").read_text() == "mine\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sweep_small.yaml"]  # none copied
    assert main(["examples", str(tmp_path), "--force"]) == 0
    assert (tmp_path / "sweep_small.yaml").read_bytes() == (
        ROOT / "examples" / "sweep_small.yaml"
    ).read_bytes()


def test_refuses_a_symlink_a_file_and_the_source(tmp_path, capsys):
    (tmp_path / "inputs.csv").symlink_to(tmp_path / "elsewhere.csv")
    assert main(["examples", str(tmp_path), "--force"]) == 2
    assert "symbolic link" in capsys.readouterr().err
    (tmp_path / "afile").write_text("x")
    assert main(["examples", str(tmp_path / "afile")]) == 2
    assert "not a folder" in capsys.readouterr().err
    assert main(["examples", str(ROOT / "examples"), "--force"]) == 2
    assert "shipped examples folder itself" in capsys.readouterr().err
