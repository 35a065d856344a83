"""frontier.boundary(): the planar workspace's boundary as the command line computes it, checked against
the 2R arm's closed-form area and the command line's own document, with the branches' samples, patches and
pieces as numpy arrays that agree with one another."""

import math
import threading

import numpy as np
import pytest

import frontier
from conftest import load, without_timings

# The areas are traced to about 1e-11 relative (the curves solve their systems to the tolerance, 1e-10
# times the workspace scale, times the perimeter); 1e-9 leaves room without hiding a wrong curve.
AREA_TOLERANCE = 1e-9


def rr_area(l1, l2):
    """The 2R arm of mechanisms/rr.cpp: q1 over pi, q2 in [pi/6, 5pi/6], area pi l1 l2 (cos a2 - cos b2)."""
    return math.pi * l1 * l2 * math.sqrt(3)


@pytest.mark.parametrize("l1, l2", [(1.0, 0.6), (1.3, 0.6), (0.8, 1.1)])
def test_the_2r_area_is_the_closed_form_at_any_link_lengths(l1, l2):
    b = frontier.boundary("rr", params={"l1": l1, "l2": l2})
    assert b.complete, b.reason
    assert b.parameters == {"l1": l1, "l2": l2}
    assert b.area == pytest.approx(rr_area(l1, l2), rel=AREA_TOLERANCE)
    assert sum(loop.signed_area for loop in b.loops) == pytest.approx(b.area, rel=1e-12)


def test_the_2r_sensitivities_are_the_closed_form_derivatives():
    b = frontier.boundary("rr", params={"l1": 1.2}, sensitivities=True)
    root3 = math.sqrt(3)
    assert b.sensitivities["l1"] == pytest.approx(math.pi * 0.6 * root3, rel=1e-6)
    assert b.sensitivities["l2"] == pytest.approx(math.pi * 1.2 * root3, rel=1e-6)
    assert frontier.boundary("rr").sensitivities is None


def test_the_document_is_the_one_the_command_line_writes(cli):
    b = frontier.boundary("rrr", params={"l1": 4.5}, order=15)
    out, done = cli("boundary", "rrr", "--param", "l1=4.5", "--order", "15")
    assert done.returncode == 0, done.stderr
    assert without_timings(b.document) == without_timings(load(out / "boundary.json"))
    with open(out / "branches.csv") as f:
        rows = np.loadtxt(f, delimiter=",", skiprows=1)
    assert np.array_equal(np.vstack([br.samples for br in b.branches]), rows[:, 2:])


def test_samples_patches_and_pieces_describe_the_same_curves():
    b = frontier.boundary("rrr")
    n = len(b.unknowns)
    assert len(b.branches) == b.document["stats"]["branches"]
    for branch in b.branches:
        assert branch.samples.shape[1] == n and len(branch.s) == len(branch.samples)
        if not branch.patches:
            continue
        # Consecutive patches meet: each begins where the one before ends, to the residual bound.
        for before, after in zip(branch.patches, branch.patches[1:]):
            assert np.max(np.abs(before(before.a_max) - after(0.0))) < 1e-6
        # The first sample is the first patch's start, the last the last patch's end.
        assert np.allclose(branch.samples[0], branch.patches[0](0.0), atol=1e-12)
        last = branch.patches[-1]
        assert np.allclose(branch.samples[-1], last(last.a_max), atol=1e-9)
        for piece in branch.pieces:
            assert piece.kind in {"outer", "interior", "point"}
            assert piece.samples.shape[1] == n
            assert np.array_equal(piece.plane, piece.samples[:, :2])
    # Vectorised evaluation is the scalar one, row by row.
    p = b.branches[0].patches[0]
    a = np.linspace(0, p.a_max, 7)
    assert np.allclose(p(a), np.vstack([p(x) for x in a]), rtol=0, atol=1e-14)
    assert b.max_residual <= b.residual_bound


def test_the_outer_loop_encloses_the_area_up_to_its_chords():
    b = frontier.boundary("rrr")
    (loop,) = b.loops
    x, y = loop.outline[:, 0], loop.outline[:, 1]
    shoelace = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    # The outline is a polygon through points of the curves at most the sample spacing apart.
    assert shoelace == pytest.approx(b.area, rel=1e-3)


def test_a_partial_result_is_returned_with_its_reason():
    b = frontier.boundary("rrr", order=1, tol=1e-15)
    assert not b.complete
    assert "order 1" in b.reason
    assert b.document["failure"] == b.reason
    assert b.branches


def test_other_python_threads_run_while_the_engine_computes():
    ticks = []
    done = threading.Event()

    def compute():
        frontier.boundary("rrr")
        done.set()

    worker = threading.Thread(target=compute)
    worker.start()
    while not done.is_set():
        ticks.append(1)
        done.wait(0.001)
    worker.join()
    # The boundary takes some 100 ms; with the lock held throughout, this thread would not tick meanwhile.
    assert len(ticks) > 10
