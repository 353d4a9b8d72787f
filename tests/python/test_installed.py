"""`cmake --install` puts a working package under PREFIX/RAMPART_PYTHON_INSTALL_DIR, and the prefix
still works when moved."""

import os
import pathlib
import shutil
import subprocess
import sys
import textwrap

import pytest

RAMPART_VARIABLES = ("RAMPART_TEMPLATE_DIR", "RAMPART_LIBRARY_DIR", "RAMPART_STRUCTURE_DIR",
                     "RAMPART_WEB_DIR", "PYTHONPATH")


def test_the_installed_package_imports_and_characterizes_from_a_moved_prefix(source, tmp_path):
    build = os.environ.get("RAMPART_BINARY_DIR")
    rel = os.environ.get("RAMPART_PYTHON_INSTALL_DIR")
    if not build or not rel:
        pytest.skip("run by ctest (RAMPART_BINARY_DIR, RAMPART_PYTHON_INSTALL_DIR)")
    installed = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(installed)], check=True,
                   capture_output=True)
    assert (installed / rel / "rampart" / "__init__.py").is_file()
    # the prefix moved after installing: its data are found beside the package, no variable set
    prefix = tmp_path / "moved"
    shutil.move(installed, prefix)
    site = prefix / rel
    script = textwrap.dedent(f"""
        import rampart
        assert rampart.__file__.startswith({str(site)!r}), rampart.__file__
        m = rampart.load_map({str(source / "data/real/freiburg1_360.bt")!r}, z_max=1.5)
        c = rampart.characterize(m, templates=[{str(source / "tests/characterize/data/ledge-750.yaml")!r}])
        assert len(c.features) >= 20, c
        # the moved prefix's data: templates, and the design library the structures are made of
        assert str(rampart.shipped_template_dir()) == {str(prefix / "share/rampart/templates")!r}
        ts = rampart.templates()
        assert ts and all(t.name for t in ts)
        assert rampart.structures.design(gap=0.2).kind == "bridge"
        print("ok", len(c.features))
    """)
    env = {k: v for k, v in os.environ.items() if k not in RAMPART_VARIABLES}
    env["PYTHONPATH"] = str(site)
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env,
                       cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("ok ")
    # the example finds the office scan beside the moved prefix's templates (share/rampart/real)
    out = tmp_path / "office.png"
    p = subprocess.run([sys.executable, str(source / "examples/python/characterize_scan.py"),
                        "--out", str(out)], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "ledge-750: regions 0 -> " in p.stdout
    assert out.stat().st_size > 20_000
