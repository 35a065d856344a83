"""frontier.slices() and frontier.surface(): slices of a spatial workspace against the Orthoglide's
closed-form slice near its pole and the command line's document; a surface's mesh as numpy arrays, whose
enclosed volume, computed here from the arrays, is the document's mesh volume, and whose volume is the
ball's."""

import math

import numpy as np
import pytest

import frontier
from conftest import load, without_timings


def test_an_orthoglide_slice_near_the_pole_has_the_closed_form_area(cli):
    (s,) = frontier.slices("orthoglide", z=[0.9])
    assert s.complete, s.reason
    assert s.slice["family"] == "z" and s.slice["level"] == 0.9
    r2 = 1 - 0.9**2  # a quarter of the square |x|, |y| <= r and three quarters of the disc of radius r
    assert s.area == pytest.approx(r2 * (1 + 3 * math.pi / 4), rel=1e-9)
    out, done = cli("slices", "orthoglide", "--z", "0.9")
    assert done.returncode == 0, done.stderr
    assert without_timings(s.document) == without_timings(load(out / "slices.json")["slices"][0])
    # The pieces carry their points in the slice's plane, consistent with the samples' first three columns.
    piece = next(p for p in s.pieces if len(p.samples) > 1)
    e1, e2, o = (np.asarray(s.slice[k]) for k in ("e1", "e2", "origin"))
    assert np.allclose(piece.plane, (piece.samples[:, :3] - o) @ np.vstack([e1, e2]).T, atol=1e-12)


def test_slices_come_z_first_then_phi_in_the_order_given():
    got = frontier.slices("ball", z=[0.5, -0.5], phi=[30], jobs=2)
    assert [(s.slice["family"], s.slice["level"]) for s in got] == [("z", 0.5), ("z", -0.5),
                                                                     ("phi", pytest.approx(math.pi / 6))]
    for s in got[:2]:
        assert s.area == pytest.approx(math.pi * (1.5**2 - 0.25), rel=1e-9)


def mesh_volume(vertices, triangles):
    """The volume a closed, outward-oriented mesh encloses: 1/6 sum of v0 . (v1 x v2)."""
    v0, v1, v2 = (vertices[triangles[:, k]] for k in range(3))
    return np.sum(np.einsum("ij,ij->i", v0, np.cross(v1, v2))) / 6


def test_a_surface_gives_its_meshes_as_arrays_and_the_ball_volume():
    m = frontier.surface("ball", levels=8, sensitivities=True)
    assert m.complete, m.reason
    l = 1.5
    assert m.volume == pytest.approx(4 * math.pi * l**3 / 3, rel=1e-6)
    assert m.sensitivities["l"] == pytest.approx(4 * math.pi * l**2, rel=1e-6)
    assert m.vertices.shape[1] == 3 and m.triangles.shape[1] == 3
    assert m.triangles.dtype.kind == "i" and m.triangles.min() >= 0
    assert m.triangles.max() < len(m.vertices)
    assert len(m.vertices) == m.document["outer"]["vertices"]
    assert len(m.triangles) == m.document["outer"]["triangles"]
    assert mesh_volume(m.vertices, m.triangles) == pytest.approx(m.mesh_volume, rel=1e-9)
    # Every vertex of the lofted mesh lies on the ball's sphere or inside it.
    assert np.max(np.linalg.norm(m.vertices, axis=1)) <= l * (1 + 1e-9)


def test_a_surface_mesh_is_within_the_tolerance_asked_of_the_traced_circles():
    l, tolerance = 1.5, 2e-4
    m = frontier.surface("ball", levels=4, mesh_tolerance=tolerance)
    assert m.complete, m.reason
    assert m.mesh_tolerance == tolerance and 0 < m.mesh_error <= tolerance
    # The rings' vertices lie on the slice circles; an edge spanning the angle d is r (1 - cos(d / 2)) from
    # its circle, and that is what the document reports at most.
    for z in np.unique(m.vertices[:, 2]):
        ring = m.vertices[m.vertices[:, 2] == z]
        if len(ring) < 3:
            continue
        r = math.sqrt(l * l - z * z)
        assert np.allclose(np.linalg.norm(ring[:, :2], axis=1), r, atol=1e-9)
        angles = np.sort(np.arctan2(ring[:, 1], ring[:, 0]))
        widest = max(np.max(np.diff(angles)), angles[0] + 2 * math.pi - angles[-1])
        assert r * (1 - math.cos(widest / 2)) <= m.mesh_error + 1e-9
    with pytest.raises(ValueError, match="mesh_tolerance"):
        frontier.surface("ball", levels=4, mesh_tolerance=-1)
