"""`cmake --install` puts an importable package where the interpreter looks (under the prefix)."""
import os
import pathlib
import subprocess
import sys

import pytest


@pytest.mark.skipif("SCRIBBLE_BUILD_DIR" not in os.environ, reason="needs the build (ctest)")
def test_cmake_install_gives_an_importable_package(tmp_path):
    subprocess.run(["cmake", "--install", os.environ["SCRIBBLE_BUILD_DIR"], "--prefix",
                    str(tmp_path)], check=True, capture_output=True)
    site = tmp_path / os.environ["SCRIBBLE_PYTHON_INSTALL_DIR"]
    names = {p.name for p in (site / "scribble").iterdir()}
    assert {"__init__.py", "__init__.pyi", "py.typed"} <= names
    assert any(n.startswith("_scribble") and n.endswith(".so") for n in names)
    env = dict(os.environ, PYTHONPATH=str(site))
    run = subprocess.run([sys.executable, "-c", "import scribble; print(scribble.__file__); "
                          "print(scribble.stipple(scribble.sample_image(), points=20).shape)"],
                         env=env, cwd=tmp_path, capture_output=True, text=True, check=True)
    where, shape = run.stdout.split("\n")[:2]
    assert pathlib.Path(where).is_relative_to(site) and shape == "(20, 2)"
