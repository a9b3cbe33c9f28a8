"""The README's example script runs, and the module gives what the CLI gives on the same job."""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import scribble

SOURCE = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = SOURCE / "python" / "examples" / "stipple_connect.py"


def test_example_script_writes_an_a5_tour(tmp_path):
    run = subprocess.run([sys.executable, str(EXAMPLE)], capture_output=True, text=True,
                         cwd=tmp_path)  # the built-in sample, to tsp.svg
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "tsp.svg").exists()
    assert "1 pen lift" in run.stdout and "ink ratio" in run.stdout
    ratio = float(run.stdout.split("ink ratio ")[1].split(",")[0])
    assert ratio == pytest.approx(1.0, abs=0.05)
    svg = (tmp_path / "tsp.svg").read_text()
    assert 'width="148mm"' in svg  # on the A5 page
    d = scribble.evaluate(scribble.sample_image(), tmp_path / "tsp.svg")
    assert d["ink_ratio"] == pytest.approx(1.0, abs=0.06)


def test_readme_python_example_runs(tmp_path):
    readme = (SOURCE / "README.md").read_text()
    code = readme.split("```python\n", 1)[1].split("```", 1)[0]
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "tsp.svg").exists() and (tmp_path / "voronoi.png").exists()


@pytest.mark.skipif("SCRIBBLE_CLI" not in os.environ, reason="needs the CLI (ctest sets it)")
def test_stipple_gives_the_clis_points(tmp_path):
    pts = tmp_path / "pts.txt"
    subprocess.run([os.environ["SCRIBBLE_CLI"], "stipple", "-q", "-o", str(pts), "-n", "700",
                    "--seed", "5", "--preprocess", "--contrast", "8"], check=True)
    cli = np.loadtxt(pts, comments="#")
    mine = scribble.stipple(scribble.sample_image(), points=700, seed=5, preprocess=True,
                            contrast=8)
    assert cli.shape == mine.shape
    np.testing.assert_allclose(mine, cli, atol=0.01)  # the file has 2-3 decimals
