"""Regions, characterize, templates and structures from Python, against the CLI and the real office
scan (TUM RGB-D fr1/360) with the test template for its 0.75 m desks."""

import gc
import json
import weakref

import numpy as np
import pytest

import rampart

LEDGE_750 = "tests/characterize/data/ledge-750.yaml"


@pytest.fixture(scope="module")
def office(source):
    return rampart.load_map(source / "data/real/freiburg1_360.bt", z_max=1.5)


def test_regions_of_the_office_floor_and_desks(office):
    r = rampart.regions(office)
    assert r.cell_region.shape == office.shape and r.cell_region.dtype == np.int32
    assert r.cell_class.shape == office.shape
    ids = [g["id"] for g in r.regions]
    assert ids == list(range(len(ids))) and len(ids) >= 2
    # every cell's region id names a region; the cells of a region are as many as it says
    assert set(np.unique(r.cell_region)) <= set(ids) | {-1}
    for g in r.regions:
        assert np.count_nonzero(r.cell_region == g["id"]) == g["cells"]
    # a region's cells are traversable, the others are not
    traversable = rampart.CELL_CLASSES.index("traversable")
    np.testing.assert_array_equal(r.cell_class == traversable, r.cell_region >= 0)
    floor = max(r.regions, key=lambda g: g["area_m2"])
    assert floor["area_m2"] > 3.0 and abs(floor["height_m"]) < 0.1
    assert r.region_at(*floor["centroid_m"]) in (floor["id"], -1)
    assert r.capability["max_step_m"] == pytest.approx(0.025)
    stricter = rampart.regions(office, min_area=1.0)
    assert 1 <= len(stricter) < len(r)


def test_characterize_finds_the_desk_ledges_as_the_cli_does(source, office, cli, tmp_path):
    c = rampart.characterize(office, templates=[source / LEDGE_750])
    assert len(c.features) >= 20 and len(c.groups) >= 2
    floor = max(c.regions.regions, key=lambda g: g["area_m2"])
    heights = {g["id"]: g["height_m"] for g in c.regions.regions}
    for f in c.features:
        assert f.template == "ledge-750"
        first, second = f.regions
        assert first == floor["id"]  # from the floor ...
        assert 0.6 < heights[second] - heights[first] < 0.9  # ... up onto a desk
        assert 0.95 < f.score <= 1.0  # accepted: P > alpha^M, score = P^(1/M)
        x, y, yaw = f.pose
        assert -np.pi <= yaw < np.pi and office.index_at(x, y) == f.anchor
    # the arrays hold the same values as the Feature objects
    np.testing.assert_array_equal(c.poses, np.array([f.pose for f in c.features]))
    np.testing.assert_array_equal(c.scores, np.array([f.score for f in c.features]))
    np.testing.assert_array_equal(c.feature_regions, np.array([f.regions for f in c.features]))
    assert c.features is c.features  # made once
    for g in c.groups:
        assert c.features[g.members[0]].score == pytest.approx(g.best_score)
        assert all(c.features[i].regions == g.regions for i in g.members)
    # the same features as `rampart characterize --json`, in the same order
    cli("characterize", "data/real/freiburg1_360.bt", "--z-max", "1.5", "--templates", LEDGE_750,
        "--json", tmp_path / "c.json")
    ref = json.loads((tmp_path / "c.json").read_text())
    assert len(ref["features"]) == len(c.features)
    for f, r in zip(c.features, ref["features"]):
        assert f.pose == pytest.approx((r["x"], r["y"], r["yaw"]))
        assert f.score == pytest.approx(r["score"]) and list(f.regions) == r["regions"]
        assert f.refined["status"] == r["refined"]["status"]
    assert [g.members for g in c.groups] == [g["features"] for g in ref["groups"]]
    mine = c.to_json()
    assert mine["features"] == ref["features"] and mine["alpha"] == ref["alpha"]
    c.save_png(office, tmp_path / "c.png")
    assert (tmp_path / "c.png").stat().st_size > 10_000


def test_characterize_with_given_regions_and_template_objects(source, office):
    r = rampart.regions(office)
    t = rampart.templates(source / LEDGE_750)
    a = rampart.characterize(office, regions=r, templates=t, refine="off")
    b = rampart.characterize(office, regions=r, templates=t, refine="off", reference=True)
    assert a.regions is r
    assert [f.pose for f in a.features] == [f.pose for f in b.features]
    assert all(f.refined["status"] == "not-run" for f in a.features)
    with pytest.raises(rampart.InputError, match="not both"):
        rampart.characterize(office, regions=r, templates=t, max_step=0.05)
    small = rampart.Map(np.zeros((10, 10), dtype=np.float32), 0.02)
    with pytest.raises(rampart.InputError) as e:
        rampart.characterize(small, regions=r, templates=t)
    assert e.value.file == "regions"
    with pytest.raises(rampart.InputError) as e:
        rampart.characterize(office, templates=t, alpha=1.5)
    assert "alpha" in str(e.value)
    with pytest.raises(rampart.InputError, match="refine"):
        rampart.characterize(office, templates=t, refine="some")


def test_features_are_a_sequence_read_from_the_result(source, office):
    c = rampart.characterize(office, templates=[source / LEDGE_750], refine="off")
    fs = c.features
    n = len(fs)
    assert n >= 20 and isinstance(fs, rampart.Features)
    assert [f.pose for f in fs] == [fs[i].pose for i in range(n)]  # iteration is indexing
    assert fs[-1].pose == fs[n - 1].pose and fs[-n].pose == fs[0].pose
    assert [f.pose for f in fs[2:7:2]] == [fs[2].pose, fs[4].pose, fs[6].pose]
    assert [f.pose for f in fs[::-1]] == [f.pose for f in fs][::-1]
    assert fs[n:] == [] and len(fs[:]) == n
    for bad in (n, -n - 1):
        with pytest.raises(IndexError):
            fs[bad]
    with pytest.raises(TypeError, match="integers or slices"):
        fs["0"]
    with pytest.raises(TypeError):
        rampart.Feature()
    with pytest.raises(AttributeError):
        fs[0].score = 1.0
    f = fs[0]
    assert isinstance(f, rampart.Feature) and f.template == c.templates[f.template_index].name
    assert f.ends[0] != f.ends[1] and f.refined["status"] == "not-run"
    assert repr(f).startswith("<rampart.Feature ledge-750 at (")
    # the same feature read twice is two objects, equal (as `in` and dict keys need); others differ
    assert fs[0] is not fs[0] and fs[0] == fs[0] and hash(fs[0]) == hash(fs[0])
    assert fs[0] != fs[1] and fs[1] in fs and {fs[2]: 1}[fs[2]] == 1 and fs[0] != "feature"
    # a Feature keeps its values when the Characterization is gone, and reading the features leaves
    # no reference cycle: the Characterization is freed with its last reference
    pose, score = f.pose, f.score
    gone = weakref.ref(c)
    del c, fs
    gc.collect()
    assert gone() is None
    assert f.pose == pose and f.score == score


def test_templates_are_the_shipped_set(source, cli):
    ts = rampart.templates()
    names = sorted(p.stem for p in (source / "data/templates").glob("*.yaml"))
    assert sorted(t.name for t in ts) == names
    listed = [line.split()[0] for line in cli("templates").splitlines() if line.strip()]
    assert [t.name for t in ts] == listed
    t = next(t for t in ts if t.name == "ledge-160")
    assert t.kind == "ledge" and len(t.symbols) == t.ny and all(len(r) == t.nx for r in t.symbols)
    assert t.with_cell_size(t.cell_m / 2).cell_m == pytest.approx(t.cell_m / 2)


def test_a_missing_or_bad_template_names_its_file(tmp_path):
    with pytest.raises(rampart.InputError) as e:
        rampart.templates(tmp_path / "none.yaml")
    assert e.value.file == str(tmp_path / "none.yaml")
    (tmp_path / "bad.yaml").write_text("name: bad\nkind: ledge\ncell_size: -1\n")
    with pytest.raises(rampart.InputError) as e:
        rampart.templates(tmp_path / "bad.yaml")
    assert e.value.file == str(tmp_path / "bad.yaml") and e.value.line is not None


def test_structures_design_matches_the_cli_and_builds(cli):
    s = rampart.structures.design(ledge=0.16)
    assert s.describe() == cli("structures", "design", "--ledge", "0.16")
    assert s.kind == "ramp" and s.bill["blocks"] == 1 and s.bill["wedges"] == 2
    assert len(s.pieces) == 3 and s.template.name == "ledge-160mm"
    report = rampart.structures.build(s)
    assert report["ok"] and sorted(report["placed"]) == [0, 1, 2]
    b = rampart.structures.design(gap=0.24, blocks=3)
    assert b.kind == "bridge" and b.span_m >= 0.24 and b.bill["blocks"] <= 3
    assert "bridge-240" in [x.name for x in rampart.structures.list()]
    with pytest.raises(rampart.InputError, match="exactly one"):
        rampart.structures.design(ledge=0.16, gap=0.16)
    with pytest.raises(rampart.InputError) as e:
        rampart.structures.design(gap=0.9)  # longer than a bridge can be (paper §III-B)
    assert "0.48 m" in e.value.message
    with pytest.raises(rampart.InputError):
        rampart.structures.design(ledge=0.16, wedges=1)
