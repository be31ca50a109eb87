"""Shared fixtures of the Python module's tests: the diffloc command line they compare against
and a scratch folder per test. ctest runs them with PYTHONPATH at the built module and
DIFFLOC_CLI at the built command line (python/CMakeLists.txt)."""
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("DIFFLOC_CLI")
    if not path or not os.path.exists(path):
        pytest.fail("DIFFLOC_CLI must name the built diffloc command line (ctest sets it)")

    def run(*args, check=True):
        result = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        if check and result.returncode != 0:
            raise AssertionError(f"diffloc {' '.join(map(str, args))}: exit "
                                 f"{result.returncode}\n{result.stderr}")
        return result

    return run


def write_box_obj(path, lo, hi):
    """An axis-aligned box as a closed OBJ mesh (12 triangles)."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    with open(path, "w") as f:
        for p in v:
            f.write("v %g %g %g\n" % p)
        for a, b, c, d in quads:
            f.write(f"f {a + 1} {b + 1} {c + 1}\nf {a + 1} {c + 1} {d + 1}\n")
