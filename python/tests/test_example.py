"""examples/numpy_array.py runs from start to end: estimates, truth and the figure it draws."""
import os
import subprocess
import sys

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "numpy_array.py")


def test_the_numpy_example_localizes_and_draws(tmp_path):
    result = subprocess.run([sys.executable, EXAMPLE, "--out", str(tmp_path)],
                            capture_output=True, text=True, env=dict(os.environ))
    assert result.returncode == 0, result.stderr
    assert "12 microphones" in result.stdout and "cut-off error" in result.stdout
    assert (tmp_path / "estimates.csv").read_text().startswith("t,x,y,z,converged")
    with open(tmp_path / "top.png", "rb") as png:
        assert png.read(8) == b"\x89PNG\r\n\x1a\n"
