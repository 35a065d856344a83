"""Matplotlib figures of Frontier's results, in the style of the command line's SVG figures (the paper's
Fig. 2 for a boundary): the workspace shaded, its outer boundary in dark blue, interior barriers in grey,
bifurcation points in red and degenerate points in orange."""

import numpy as np

OUTER = "#0b2e59"
INTERIOR = "#7a7a7a"
REGION = "#d6e6f5"
BIFURCATION = "#e74c3c"
DEGENERATE = "#e67e22"


def _axes(ax, projection=None):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    figure = plt.figure()
    return figure.add_subplot(projection=projection)


def _plane_point(boundary, U):
    """A point of the unknowns in the figure's plane: slice coordinates for a slice, else (U_1, U_2)."""
    s = boundary.slice
    if s is None:
        return U[:2]
    d = U[:3] - np.asarray(s["origin"])
    return np.array([np.dot(s["e1"], d), np.dot(s["e2"], d)])


def _axis_labels(boundary):
    mechanism = boundary.document["mechanism"]
    names = boundary.slice["axes"] if boundary.slice else (list(mechanism["outputs"]) + ["u1", "u2"])[:2]
    unit = mechanism.get("output_unit", "")
    return [f"{n} [{unit}]" if unit else n for n in names]


def plot_boundary(boundary, ax=None, points=True, region=True):
    """The boundary's region, its outer and interior pieces and (with `points`) its bifurcation and
    degenerate points, numbered once per position. Returns the axes."""
    ax = _axes(ax)
    if region:
        for loop in boundary.loops:
            colour = REGION if loop.kind == "outer" else "white"
            ax.fill(loop.outline[:, 0], loop.outline[:, 1], color=colour, zorder=0, linewidth=0)
    for piece in boundary.pieces:
        if piece.kind == "point" or len(piece.plane) < 2:
            continue
        outer = piece.kind == "outer"
        ax.plot(piece.plane[:, 0], piece.plane[:, 1], color=OUTER if outer else INTERIOR,
                linewidth=1.6 if outer else 0.9, linestyle="-" if outer else "--", zorder=2)
    x_label, y_label = _axis_labels(boundary)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_aspect("equal", adjustable="datalim")
    title = f"Workspace boundary: {boundary.mechanism}"
    if boundary.slice:
        title += f" at {boundary.slice['label']}"
    if boundary.area is not None:
        title += f"  (area {boundary.area:.6f})"
    ax.set_title(title)
    if points:  # last: the labels are placed in the settled view
        _mark_points(ax, boundary)
    return ax


def _span(boundary):
    """The larger side of the box around the pieces in the plane (1 when there are none)."""
    planes = [p.plane for p in boundary.pieces if len(p.plane)]
    if not planes:
        return 1.0
    points = np.vstack(planes)
    return float(np.max(points.max(axis=0) - points.min(axis=0))) or 1.0


def _mark_points(ax, boundary):
    """Bifurcation and degenerate points (not ends, not mirrors), numbered once per position."""
    placed = []
    span = _span(boundary)
    for p in boundary.points:
        if p.type == "end" or p.mirror_of is not None:
            continue
        q = _plane_point(boundary, p.U)
        if any(np.linalg.norm(q - r) < 1e-6 * span for r in placed):
            continue
        placed.append(q)
        colour = DEGENERATE if p.type == "degenerate" else BIFURCATION
        ax.plot(q[0], q[1], "o", color=colour, markersize=4, zorder=3)
    _place_labels(ax, placed)


_LABEL_SIZE = 7  # points
# Unit directions of the candidate spots around a marker, the upper right first, as the SVG figures do.
_DIRECTIONS = [(1, 1), (1, -1), (-1, 1), (-1, -1), (1, 0), (-1, 0), (0, 1), (0, -1)]


def _overlaps(a, b):
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


def _distance(ring):
    """How far from its marker, in points, a label of the ring is set: beside the marker, then 5 points out
    a ring."""
    return 3.0 + 5.0 * ring


def _spot(direction, distance):
    """The offset in points and the alignment of a label `distance` points from its marker in `direction`."""
    dx, dy = direction
    return dict(xytext=(dx * distance, dy * distance),
                ha="left" if dx > 0 else "right" if dx < 0 else "center",
                va="bottom" if dy > 0 else "top" if dy < 0 else "center")


def _place_labels(ax, points):
    """Numbers 1, 2, ... beside the markers at `points`, each at the first spot of rings of candidates around
    its marker, farther out ring by ring, where its text overlaps no marker and no label placed before it; a
    label set away from its marker gets a thin leader line. The spots are tested on the rendered text in the
    axes' final pixel coordinates, so the view is settled first."""
    if not points:
        return
    from matplotlib.text import Text
    from matplotlib.transforms import Bbox

    ax.autoscale_view()
    ax.apply_aspect()
    renderer = ax.figure.canvas.get_renderer()
    radius = 2.5 * ax.figure.dpi / 72.0
    occupied = [Bbox.from_extents(x - radius, y - radius, x + radius, y + radius)
                for x, y in ax.transData.transform(np.asarray(points))]
    spots = [(ring, d) for ring in range(6) for d in _DIRECTIONS]
    leader = dict(arrowstyle="-", linewidth=0.4, color="#555555", shrinkA=0, shrinkB=2)
    for number, point in enumerate(points, start=1):
        trial = ax.annotate(str(number), point, xytext=(0, 0), textcoords="offset points",
                            fontsize=_LABEL_SIZE)
        chosen = (0, _DIRECTIONS[0])  # crowded all round: the first spot
        for ring, direction in spots:
            spot = _spot(direction, _distance(ring))
            trial.xyann = spot["xytext"]
            trial.set_ha(spot["ha"])
            trial.set_va(spot["va"])
            trial.update_positions(renderer)
            if not any(_overlaps(Text.get_window_extent(trial, renderer), other) for other in occupied):
                chosen = (ring, direction)
                break
        trial.remove()
        ring, direction = chosen
        label = ax.annotate(str(number), point, textcoords="offset points", fontsize=_LABEL_SIZE, zorder=4,
                            arrowprops=leader if ring > 0 else None, **_spot(direction, _distance(ring)))
        label.update_positions(renderer)
        occupied.append(Text.get_window_extent(label, renderer))


def plot_surface(surface, ax=None, interior=True):
    """The outer surface shaded, and (with `interior`) the interior sheets lighter, on 3-D axes."""
    ax = _axes(ax, projection="3d")
    v, t = surface.vertices, surface.triangles
    if len(t):
        ax.plot_trisurf(v[:, 0], v[:, 1], v[:, 2], triangles=t, color=REGION, edgecolor=OUTER,
                        linewidth=0.1, alpha=0.9)
    if interior and len(surface.interior_triangles):
        w = surface.interior_vertices
        ax.plot_trisurf(w[:, 0], w[:, 1], w[:, 2], triangles=surface.interior_triangles, color=INTERIOR,
                        alpha=0.4, linewidth=0)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    name = surface.document.get("mechanism", "")
    if surface.volume is not None:
        ax.set_title(f"Workspace boundary surface: {name}  (volume {surface.volume:.6f})")
    return ax


def plot_sweep(sweep, ax=None):
    """The measure against the one varying parameter, or a colour map over the first two."""
    ax = _axes(ax)
    varying = [name for name, values in sweep.axes if len(values) > 1]
    if not varying:
        raise ValueError("no parameter of the sweep varies: there is nothing to plot")
    if len(varying) == 1:
        x = sweep.columns[varying[0]]
        ax.plot(x, sweep.values, "o-", color=OUTER)
        ax.set_xlabel(varying[0])
        ax.set_ylabel(sweep.measure)
    elif len(varying) == 2:
        x, y = sweep.columns[varying[0]], sweep.columns[varying[1]]
        nx = len(dict(sweep.axes)[varying[0]])
        shape = (-1, nx)
        mesh = ax.pcolormesh(x.reshape(shape), y.reshape(shape), sweep.values.reshape(shape), shading="auto")
        ax.figure.colorbar(mesh, ax=ax, label=sweep.measure)
        ax.set_xlabel(varying[0])
        ax.set_ylabel(varying[1])
    else:
        raise ValueError(f"{len(varying)} parameters of the sweep vary ({', '.join(varying)}): a figure "
                         "shows one or two")
    ax.set_title(f"{sweep.measure} over the designs")
    return ax
