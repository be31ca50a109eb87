"""Known answers for meshes, wedges and paths through the Python module."""
import math

import numpy as np
import pytest

import diffloc
from conftest import write_box_obj


def test_a_box_obstacle_has_its_twelve_edges_as_right_angled_wedges(tmp_path):
    path = tmp_path / "box.obj"
    write_box_obj(path, (0, 0, 0), (1.0, 0.6, 0.4))
    mesh = diffloc.Mesh.load(str(path), interior=(3, 3, 3))  # the air is outside the box
    assert len(mesh) == 12
    w = mesh.wedges()
    assert len(w) == 12
    np.testing.assert_allclose(w["theta_w"], math.pi / 2, atol=1e-9)
    np.testing.assert_allclose(w["n"], 1.5, atol=1e-9)
    # (assimp reads the file's coordinates as 32-bit floats)
    np.testing.assert_allclose(sorted(w["length_m"]), [0.4] * 4 + [0.6] * 4 + [1.0] * 4,
                               atol=1e-6)
    # Each face normal points away from the box (into the air).
    centre = np.array([0.5, 0.3, 0.2])
    mid = (w["a"] + w["b"]) / 2
    for normal in ("n1", "n2"):
        assert np.all(np.einsum("ij,ij->i", w[normal], mid - centre) > 0)


def test_shoebox_paths_have_the_image_source_delays(tmp_path):
    path = tmp_path / "room.obj"
    size = np.array([5.0, 4.0, 3.0])
    write_box_obj(path, (0, 0, 0), size)
    s, r = np.array([1.0, 1.5, 1.2]), np.array([3.5, 2.0, 1.6])
    mesh = diffloc.Mesh.load(str(path), interior=r)
    c = 343.0
    paths = diffloc.paths(mesh, s, r, max_order=1, speed_of_sound=c)
    assert sorted(p["kind"] for p in paths) == ["direct"] + ["reflection"] * 6
    images = [s]
    for axis in range(3):
        for wall in (0.0, size[axis]):
            image = s.copy()
            image[axis] = 2 * wall - s[axis]
            images.append(image)
    expected = sorted(np.linalg.norm(image - r) / c for image in images)
    np.testing.assert_allclose(sorted(p["delay_s"] for p in paths), expected, atol=1e-9)
    direct = next(p for p in paths if p["kind"] == "direct")
    np.testing.assert_allclose(direct["direction"], (s - r) / np.linalg.norm(s - r), atol=1e-12)
    assert direct["points"].shape == (2, 3)
    assert direct["gain"].shape == diffloc.bands_hz.shape
    # A unit point source heard directly: |p| = 1 / d in every band (spherical spreading).
    d = np.linalg.norm(s - r)
    np.testing.assert_allclose(np.abs(direct["gain"]), 1 / d, rtol=1e-9)


def test_bad_mesh_input_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="no-such.obj"):
        diffloc.Mesh.load(str(tmp_path / "no-such.obj"))
    path = tmp_path / "room.obj"
    write_box_obj(path, (0, 0, 0), (5, 4, 3))
    mesh = diffloc.Mesh.load(str(path), interior=(1, 1, 1))
    with pytest.raises(ValueError, match="up"):
        diffloc.Mesh.load(str(path), up="x")
    with pytest.raises(ValueError, match="source"):
        diffloc.paths(mesh, (1, 1), (2, 2, 2))
    with pytest.raises(ValueError, match="material"):
        diffloc.paths(mesh, (1, 1, 1), (2, 2, 2), material="cheese")
