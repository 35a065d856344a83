"""The figures: a boundary, a slice, a surface and a sweep drawn with matplotlib, onto axes given or new."""

import matplotlib.pyplot as plt
from matplotlib.text import Text

import frontier


def test_a_boundary_is_drawn_with_its_region_pieces_and_points(tmp_path):
    b = frontier.boundary("rrr")
    ax = b.plot()
    outer = [p for p in b.pieces if p.kind == "outer" and len(p.plane) > 1]
    assert len(ax.lines) >= len(outer)
    assert ax.patches  # the shaded region
    assert "31.4975" in ax.get_title()
    ax.figure.savefig(tmp_path / "rrr.png")
    assert (tmp_path / "rrr.png").stat().st_size > 1000
    plt.close(ax.figure)


def test_the_point_labels_do_not_overlap():
    # The RRR's bifurcation points, some close together (the paper's Fig. 2): one number a marker, and no two
    # numbers overlap once the figure is rendered.
    b = frontier.boundary("rrr")
    ax = b.plot()
    figure = ax.figure
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    boxes = [Text.get_window_extent(t, renderer) for t in ax.texts]  # the numbers, not their leaders
    numbers = sorted(int(t.get_text()) for t in ax.texts)
    markers = [line for line in ax.lines if line.get_marker() == "o"]
    assert numbers == list(range(1, len(markers) + 1)) and len(markers) >= 10
    for i, a in enumerate(boxes):
        for j in range(i):
            assert not a.overlaps(boxes[j]), (ax.texts[i].get_text(), ax.texts[j].get_text())
    plt.close(figure)


def test_a_slice_uses_its_plane_axes_and_given_axes():
    (s,) = frontier.slices("ball", z=[0.5])
    figure, ax = plt.subplots()
    assert s.plot(ax=ax) is ax
    assert ax.get_xlabel().startswith("x") and "z = 0.5" in ax.get_title()
    plt.close(figure)


def test_a_surface_and_a_sweep_are_drawn():
    ax = frontier.surface("ball", levels=5).plot()
    assert ax.name == "3d" and ax.collections
    plt.close(ax.figure)
    ax = frontier.sweep("rr", {"l1": (0.5, 1.5, 3), "l2": (0.5, 0.7, 2)}).plot()
    assert ax.collections  # the colour map
    plt.close(ax.figure)
