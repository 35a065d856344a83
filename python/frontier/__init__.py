"""Frontier from Python: workspace boundaries of mechanisms by higher-order continuation.

The functions mirror the command line (same defaults, same options, same documents):

    import frontier
    frontier.mechanisms()                       # the names compiled in
    b = frontier.boundary("rrr")                # frontier boundary rrr
    b.area, b.branches[0].samples, b.loops[0].outline, b.plot()
    s = frontier.slices("orthoglide", z=[0.5])  # frontier slices orthoglide --z 0.5
    m = frontier.surface("ball", levels=8)      # frontier surface ball --levels 8
    m.vertices, m.triangles, m.volume
    frontier.sweep("rr", {"l1": (0.5, 1.5, 5)}) # frontier sweep rr --param l1=0.5:1.5:5
    frontier.optimize("rr", {"l1": (0.2, 1.6), "l2": (0.4, 1.8)}, sum="l1+l2=1.6")

A mechanism or parameter problem raises MechanismError, arguments that do not apply to the mechanism
raise UsageError (a ValueError), each with the command line's message. A computation that completes only
in part returns its result with ``.complete == False`` and the reason in ``.reason``. The interpreter's
lock is released while the engine computes, so other Python threads run meanwhile.
"""

import math

from . import _frontier
from ._frontier import MechanismError, UsageError
from .results import Boundary, Branch, Loop, Optimum, Patch, Piece, Point, Surface, Sweep

__version__ = _frontier.__version__
__all__ = ["mechanisms", "describe", "boundary", "slices", "surface", "sweep", "optimize", "MechanismError",
           "UsageError", "Boundary", "Branch", "Loop", "Optimum", "Patch", "Piece", "Point", "Surface",
           "Sweep"]


def mechanisms():
    """The names of the mechanisms compiled in (``frontier list``)."""
    return _frontier.mechanisms()


def describe(name):
    """A mechanism's outputs, joints (with their limits), parameters (name: default value), unknowns,
    description and source file."""
    return _frontier.describe(name)


def _job_args(params, order, tol, seeds, jobs=None, sensitivities=False):
    args = _frontier.Options()
    args.parameters = {str(k): float(v) for k, v in (params or {}).items()}
    args.order = _whole(order, "order", 0)
    args.tolerance = 0.0 if tol is None else float(tol)
    args.seeds = _whole(seeds, "seeds", 24)
    args.jobs = _whole(jobs, "jobs", 0)
    args.sensitivities = bool(sensitivities)
    return args


def _whole(value, name, default):
    if value is None:
        return default
    if int(value) != value:
        raise ValueError(f"{name} must be a whole number, not {value!r}")
    return int(value)


def boundary(name, params=None, order=None, tol=None, sensitivities=False, seeds=24):
    """The workspace boundary of a planar mechanism (``frontier boundary NAME``).

    params: parameter overrides {name: value}; order: the Taylor order K of the patches; tol: the bound on
    |R| along every patch, times the workspace scale (both default to the mechanism's own); sensitivities:
    also d area / d p of every parameter (``.sensitivities``); seeds: joint-space samples projected onto
    the system as extra starts.
    """
    return Boundary(*_frontier.boundary(name, _job_args(params, order, tol, seeds, None, sensitivities)))


def slices(name, z=None, phi=None, count=None, params=None, order=None, tol=None, sensitivities=False,
           seeds=24, jobs=None):
    """Slices of a spatial workspace (``frontier slices NAME``): one Boundary per slice, z levels first,
    then the planes through the z axis at the angles `phi` [degrees]; with neither, `count` evenly spaced z
    levels over the sampled extent (6 by default). jobs: slices computed at once (default: every core).
    """
    z = [float(v) for v in (z or [])]
    phi = [float(v) for v in (phi or [])]
    docs = _frontier.slices(name, _job_args(params, order, tol, seeds, jobs, sensitivities), z, phi,
                            _whole(count, "count", 0))
    return [Boundary(j, c) for j, c in docs]


def surface(name, levels=50, kind="serial", params=None, order=None, tol=None, sensitivities=False,
            seeds=24, jobs=None, mesh_tolerance=None):
    """The boundary surface of a spatial workspace from `levels` z slices (``frontier surface NAME``), or
    with kind="parallel" its parallel singularities as open sheets; sensitivities: also d volume / d p;
    mesh_tolerance: the outer mesh's largest distance from the traced loops (default: 1e-3 x the largest
    slice's size)."""
    levels = _whole(levels, "levels", 50)
    if not 3 <= levels <= 2000:
        raise ValueError(f"levels must be in [3, 2000], not {levels}")
    tolerance = 0.0 if mesh_tolerance is None else float(mesh_tolerance)  # 0: the engine's default
    if mesh_tolerance is not None and not (math.isfinite(tolerance) and tolerance > 0):
        raise ValueError(f"mesh_tolerance must be a positive distance, not {mesh_tolerance}")
    return Surface(*_frontier.surface(name, _job_args(params, order, tol, seeds, jobs, sensitivities),
                                      levels, kind, tolerance))


def sweep(name, params, levels=12, jobs=None, shard=(1, 1)):
    """Areas (planar) or volumes (spatial) and their gradients over a grid of designs
    (``frontier sweep NAME``).

    params: {name: (lo, hi, n)} for n evenly spaced values with both ends, {name: value} to fix one, or
    {name: [v1, v2, ...]}; the first parameter varies fastest. levels: z levels of each spatial design's
    surface; jobs: designs computed at once (default: every core); shard: (I, K), the I-th of K
    interleaved parts of the grid.
    """
    axes = [(str(k), _axis_values(str(k), v)) for k, v in params.items()]
    index, count = shard
    csv_text = _frontier.sweep(name, axes, _whole(levels, "levels", 12), _whole(jobs, "jobs", 0),
                               _whole(index, "shard", 1) - 1, _whole(count, "shard", 1))
    return Sweep(csv_text, axes)


def _axis_values(name, spec):
    if isinstance(spec, tuple) and len(spec) == 3:
        lo, hi, n = spec
        n = _whole(n, f"the count of '{name}'", 1)
        if n < 1:
            raise ValueError(f"'{name}' needs at least one value")
        return [float(lo)] if n == 1 else [lo + (hi - lo) * i / (n - 1) for i in range(n)]
    if isinstance(spec, (int, float)):
        return [float(spec)]
    return [float(v) for v in spec]


def optimize(name, vary, maximize=None, sum=None, levels=12):
    """The design of largest area or volume within bounds and an optional budget (``frontier optimize``).

    vary: {name: (lo, hi)}; maximize: "area" or "volume" (the mechanism's own by default); sum: a budget on
    a sum of parameters, "P1+P2+...=S"; levels: z levels of each spatial design's surface.
    """
    bounds = [(str(k), float(lo), float(hi)) for k, (lo, hi) in vary.items()]
    return Optimum(_frontier.optimize(name, bounds, maximize or "", sum or "", _whole(levels, "levels", 12)))
