"""Registry: shipped topologies, plugin entry points (tests/plugin_pkg), broken plugins.

The test plugin is not installed: conftest.py puts it, with its entry points, on this
session's sys.path only.
"""

from __future__ import annotations

import logging
from importlib import metadata
from pathlib import Path

import pytest

import prismgen.cli.app as cli
from prismgen import paths
from prismgen.errors import PrismgenError
from prismgen.model import registry
from prismgen.model.topology import Topology

SHIPPED_NAMES = {
    "paper_triangular_2stage",
    "prism_p3_l1_plate",
    "prism_p4_l1_plate",
    "snelson_p3",
    "snelson_p4",
    "snelson_p6",
}


@pytest.fixture(autouse=True)
def _fresh():
    registry.refresh()
    yield
    registry.refresh()


def test_shipped_paths_and_names():
    paths = registry.shipped_topology_paths()
    assert {p.stem for p in paths} >= SHIPPED_NAMES
    assert all(p.parent == registry.shipped_dir() for p in paths)
    assert registry.shipped_topologies()["snelson_p3"] == registry.shipped_dir() / "snelson_p3.yaml"


@pytest.mark.parametrize("name", sorted(SHIPPED_NAMES))
def test_shipped_topology_names_match_files(name):
    t = registry.get_topology(name)
    assert t.name == name


def test_list_and_get():
    entries = {e.name: e for e in registry.list_topologies()}
    assert SHIPPED_NAMES <= set(entries)
    assert all(entries[n].source == "shipped" for n in SHIPPED_NAMES)
    assert isinstance(registry.get_topology("snelson_p6"), Topology)
    assert "prism" in {f.name for f in registry.list_families()}
    with pytest.raises(PrismgenError, match="unknown topology 'nope'"):
        registry.get_topology("nope")


def test_load_any(tmp_path):
    path = registry.shipped_dir() / "snelson_p4.yaml"
    assert registry.load_any(str(path)).name == "snelson_p4"
    assert registry.load_any(path).name == "snelson_p4"
    assert registry.load_any("snelson_p4").source_path == str(path)
    with pytest.raises(PrismgenError, match="neither a file nor a registered topology"):
        registry.load_any("no_such_thing")
    with pytest.raises(PrismgenError, match="cannot read"):
        registry.load_any(str(tmp_path / "missing.yaml"))


def test_shipped_dir_missing_is_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.setenv(registry.ENV_DIR, str(tmp_path))
    monkeypatch.setattr(paths, "PACKAGE_DIR", tmp_path / "site" / "prismgen")
    monkeypatch.setattr(paths, "CHECKOUT_DIR", tmp_path / "site")
    with pytest.raises(PrismgenError, match="prismgen/data/topologies.*pip install -e"):
        registry.shipped_dir()


def test_env_dir_override(monkeypatch, tmp_path):
    src = registry.shipped_dir()
    for p in src.glob("*.yaml"):
        (tmp_path / p.name).write_bytes(p.read_bytes())
    monkeypatch.setenv(registry.ENV_DIR, str(tmp_path))
    assert registry.shipped_dir() == tmp_path


def test_shipped_entry_point_declared():
    eps = metadata.entry_points(group=registry.GROUP)
    values = {ep.value for ep in eps}
    if registry.SHIPPED_VALUE not in values:
        pytest.skip("prismgen is not installed (pip install -e .)")
    ep = next(ep for ep in eps if ep.value == registry.SHIPPED_VALUE)
    assert ep.load() is registry.shipped_topologies


def test_the_shipped_family_comes_by_name_from_formfind():
    """The model layer names the form-found family `prism` and loads it only when a family is
    asked for; a failure there is a broken entry, and the topologies still load."""
    from prismgen.formfind import families as found

    assert registry.SHIPPED_FAMILIES_VALUE == found.__name__
    assert registry.get_family("prism").factory is found.prism
    assert registry.get_family("prism").source == "shipped"


def test_a_broken_shipped_family_is_listed_and_the_topologies_still_load(monkeypatch):
    monkeypatch.setattr(registry, "SHIPPED_FAMILIES_VALUE", "prismgen_no_such_module")
    registry.refresh()
    assert registry.get_topology("snelson_p3").name == "snelson_p3"
    assert "prism" not in {f.name for f in registry.list_families()}
    broken = {b.name: b.error for b in registry.broken_plugins()}
    assert "ModuleNotFoundError" in broken["shipped_families"]


def test_fake_plugins(monkeypatch, caplog):
    """Plugin shapes the registry accepts, without installing anything."""
    from prismgen.model.families import prism

    class Obj:
        TOPOLOGIES = {"fake_built": prism(3, 1, "snelson", name="fake_built")}
        FAMILIES = {"fake_family": lambda **kw: prism(3, 1, **kw)}

    def callable_plugin():
        return {"fake_factory": lambda: prism(4, 1, "snelson", name="fake_factory")}

    def bad_value():
        return {"fake_bad": 42}

    def failing_factory():
        return {"fake_failing": lambda: 1 / 0}

    objects = {
        "obj": Obj,
        "call": callable_plugin,
        "badvalue": bad_value,
        "failing": failing_factory,
        "dup": lambda: {"snelson_p3": Path("/nowhere.yaml")},
        "notcallable": 5,
    }

    class FakeEP:
        def __init__(self, name):
            self.name, self.value, self.dist = name, f"fake:{name}", None

        def load(self):
            if self.name == "import":
                raise ImportError("no module named fake")
            return objects[self.name]

    fakes = [FakeEP(n) for n in [*objects, "import"]]
    monkeypatch.setattr(registry, "_entry_points", lambda: fakes)
    with caplog.at_level(logging.WARNING, logger="prismgen.model.registry"):
        entries = {e.name: e for e in registry.list_topologies()}
    assert entries["fake_built"].source == "plugin obj"
    assert registry.get_topology("fake_built").name == "fake_built"
    assert registry.get_topology("fake_factory").name == "fake_factory"
    with pytest.raises(PrismgenError, match="factory failed"):
        registry.get_topology("fake_failing")
    assert entries["snelson_p3"].source == "shipped"  # the duplicate was ignored
    broken = {b.name: b.error for b in registry.broken_plugins()}
    assert set(broken) == {"badvalue", "notcallable", "import"}
    assert "ImportError" in broken["import"]
    assert "import" in caplog.text
    assert registry.get_family("fake_family").factory().name == "paper_p3_l1"


def test_plugin_is_visible_to_this_session_only():
    import conftest

    dist = metadata.distribution("prismgen-testplugin")
    assert Path(str(dist.locate_file(""))) == conftest.PLUGIN_DIR
    assert {ep.name for ep in dist.entry_points} == {"testplugin", "testplugin_broken"}


def test_plugin_topology_and_family(tmp_path, capsys):
    entries = {e.name: e for e in registry.list_topologies()}
    assert "plugin_snelson_p5" in entries
    assert entries["plugin_snelson_p5"].source.startswith("plugin testplugin")
    t = registry.get_topology("plugin_snelson_p5")
    assert t.name == "plugin_snelson_p5" and len(t.bars) == 5
    family = registry.get_family("pentagon_tower")
    assert family.source.startswith("plugin testplugin")
    assert len(family.factory(stages=3).bars) == 15
    out = tmp_path / "tower.yaml"
    assert cli.main(["new", "pentagon_tower", "--stages", "2", "-o", str(out)]) == 0
    assert cli.main(["validate", str(out)]) == 0


def test_broken_plugin_is_reported_and_others_still_load(capsys, caplog):
    with caplog.at_level(logging.WARNING, logger="prismgen.model.registry"):
        broken = {b.name: b for b in registry.broken_plugins()}
    assert "testplugin_broken" in broken
    assert "broken on purpose" in broken["testplugin_broken"].error
    assert "testplugin_broken" in caplog.text
    assert "plugin_snelson_p5" in {e.name for e in registry.list_topologies()}
    assert cli.main(["list"]) == 0
    out = capsys.readouterr().out
    assert "plugin_snelson_p5" in out and "pentagon_tower" in out
    line = next(x for x in out.splitlines() if "testplugin_broken" in x)
    assert "BROKEN" in line and "broken on purpose" in line
