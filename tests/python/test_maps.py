"""rampart.Map and rampart.load_map: numpy round trips, every format the CLI reads, bad input."""

import json
import math

import numpy as np
import pytest

import rampart


def grid(nx=7, ny=5):
    h = np.linspace(-0.25, 1.0, nx * ny, dtype=np.float32).reshape(ny, nx)
    h[1, 2] = np.nan
    h[4, 6] = np.nan
    return h


def test_map_from_numpy_keeps_heights_nan_resolution_and_origin():
    h = grid()
    m = rampart.Map(h, 0.05, origin=(-1.0, 2.5))
    assert m.shape == (5, 7) and (m.size_x, m.size_y) == (7, 5)
    assert m.resolution == 0.05 and m.origin == (-1.0, 2.5)
    assert m.extent == pytest.approx((-1.0, -1.0 + 7 * 0.05, 2.5, 2.5 + 5 * 0.05))
    out = m.heights
    assert out.dtype == np.float32 and out.shape == (5, 7)
    np.testing.assert_array_equal(out, h)  # NaN where NaN, every other value bit for bit
    # row iy is y: cell (ix=3, iy=4) is heights[4, 3]
    x, y = m.cell_center(3, 4)
    assert m.height_at(x, y) == h[4, 3]
    assert m.index_at(x, y) == (3, 4)
    assert m.index_at(-5.0, 0.0) is None
    assert math.isnan(m.height_at(*m.cell_center(2, 1)))
    s = m.stats()
    assert (s["cells"], s["known"]) == (35, 33)


def test_float64_heights_round_to_float32_and_the_view_writes_through():
    h = grid().astype(np.float64) + 1e-9
    m = rampart.Map(h, 0.1)
    np.testing.assert_array_equal(m.heights, h.astype(np.float32))
    m.heights[0, 0] = 2.5
    assert m.height_at(*m.cell_center(0, 0)) == 2.5
    m.heights = np.zeros((5, 7))
    assert m.stats()["height_max_m"] == 0.0
    with pytest.raises(ValueError, match=r"heights: expected shape \(5, 7\)"):
        m.heights = np.zeros((7, 5), dtype=np.float32)


def test_native_map_round_trip_through_numpy(tmp_path):
    h = grid()
    m = rampart.Map(h, 0.02, origin=(0.5, -0.5))
    m.save(tmp_path / "m.yaml")
    assert (tmp_path / "m.png").is_file()
    back = rampart.load_map(tmp_path / "m.yaml")
    assert back.resolution == pytest.approx(0.02) and back.origin == pytest.approx((0.5, -0.5))
    b = back.heights
    np.testing.assert_array_equal(np.isnan(b), np.isnan(h))
    # the 16-bit format keeps every known height within half its quantum
    q = (np.nanmax(h) - np.nanmin(h)) / 65534.0
    assert np.nanmax(np.abs(b - h)) <= q / 2 + 1e-7


@pytest.mark.parametrize("path, flags", [
    ("data/real/freiburg1_360.bt", {"z_max": 1.5}),
    ("data/real/room_scan1.pcd", {}),
    ("data/real/office1.pcd", {"level_floor": True}),
])
def test_real_scans_load_as_the_cli_reads_them(source, cli, path, flags):
    m = rampart.load_map(source / path, **flags)
    cli_flags = []
    for k, v in flags.items():
        cli_flags += [f"--{k.replace('_', '-')}"] + ([] if v is True else [v])
    info = json.loads(cli("map", "info", path, "--json", *cli_flags))
    assert [m.size_x, m.size_y] == info["size"]
    assert m.resolution == pytest.approx(info["resolution_m"])
    assert list(m.origin) == pytest.approx(info["origin_m"])
    s = m.stats()
    assert s["height_min_m"] == pytest.approx(info["height_min_m"])
    assert s["height_max_m"] == pytest.approx(info["height_max_m"])
    assert s["unknown_fraction"] == pytest.approx(info["unknown_fraction"])


def test_a_ply_point_cloud_loads(tmp_path):
    # a 0.2 m square of points at z = 0.1 on a 1 cm grid: 2 cm cells all at 0.1
    pts = [(x * 0.01, y * 0.01, 0.1) for x in range(20) for y in range(20)]
    text = "ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n" \
           "property float z\nend_header\n" % len(pts)
    text += "".join("%g %g %g\n" % p for p in pts)
    (tmp_path / "square.ply").write_text(text)
    m = rampart.load_map(tmp_path / "square.ply", resolution=0.02, min_points=1)
    known = m.heights[~np.isnan(m.heights)]
    assert known.size >= 81
    np.testing.assert_allclose(known, 0.1, atol=1e-6)


def test_wrong_dtype_shape_resolution_and_missing_files_raise_naming_them(tmp_path):
    with pytest.raises(TypeError, match="heights: expected dtype float32 or float64, got int64"):
        rampart.Map(np.zeros((3, 3), dtype=np.int64), 0.1)
    with pytest.raises(TypeError, match="heights: expected a numpy array, got list"):
        rampart.Map([[0.0]], 0.1)
    with pytest.raises(ValueError, match="heights: expected a 2-D array"):
        rampart.Map(np.zeros(9, dtype=np.float32), 0.1)
    for bad in (float("nan"), 0.0, -0.1, float("inf")):
        with pytest.raises(rampart.InputError) as e:
            rampart.Map(np.zeros((3, 3), dtype=np.float32), bad)
        assert e.value.file == "resolution" and "finite positive" in e.value.message
        assert isinstance(e.value, ValueError) and isinstance(e.value, rampart.Error)
    with pytest.raises(rampart.InputError) as e:
        rampart.Map(np.zeros((3, 3), dtype=np.float32), 0.1, origin=(float("nan"), 0))
    assert e.value.file == "origin[0]"
    missing = str(tmp_path / "missing.yaml")
    with pytest.raises(rampart.InputError) as e:
        rampart.load_map(missing)
    assert e.value.file == missing and str(e.value).startswith(missing)
    with pytest.raises(rampart.InputError) as e:
        rampart.load_map(tmp_path / "map.xyz")
    assert e.value.file == str(tmp_path / "map.xyz")
    with pytest.raises(TypeError, match="path: expected a path"):
        rampart.load_map(3)
    with pytest.raises(rampart.InputError, match="cell_height"):
        rampart.load_map(missing, cell_height="middle")


def test_a_bad_yaml_map_reports_its_line(tmp_path):
    (tmp_path / "bad.yaml").write_text("image: bad.png\nresolution: fast\norigin: [0, 0]\n"
                                       "height_min: 0\nheight_max: 1\n")
    with pytest.raises(rampart.InputError) as e:
        rampart.load_map(tmp_path / "bad.yaml")
    assert e.value.file == str(tmp_path / "bad.yaml")
    assert e.value.line == 2
