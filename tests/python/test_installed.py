"""`cmake --install` puts a working package under PREFIX/RAMPART_PYTHON_INSTALL_DIR."""

import os
import pathlib
import subprocess
import sys
import textwrap

import pytest


def test_the_installed_package_imports_and_characterizes(source, tmp_path):
    build = os.environ.get("RAMPART_BINARY_DIR")
    rel = os.environ.get("RAMPART_PYTHON_INSTALL_DIR")
    if not build or not rel:
        pytest.skip("run by ctest (RAMPART_BINARY_DIR, RAMPART_PYTHON_INSTALL_DIR)")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / rel
    assert (site / "rampart" / "__init__.py").is_file()
    script = textwrap.dedent(f"""
        import rampart
        assert rampart.__file__.startswith({str(site)!r}), rampart.__file__
        m = rampart.load_map({str(source / "data/real/freiburg1_360.bt")!r}, z_max=1.5)
        c = rampart.characterize(m, templates=[{str(source / "tests/characterize/data/ledge-750.yaml")!r}])
        assert len(c.features) >= 20, c
        # the installed data: templates from PREFIX/share/rampart/templates
        assert str(rampart.shipped_template_dir()) == {str(prefix / "share/rampart/templates")!r}
        assert len(rampart.templates()) >= 1
        print("ok", len(c.features))
    """)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    env["RAMPART_TEMPLATE_DIR"] = str(prefix / "share/rampart/templates")
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env,
                       cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("ok ")
