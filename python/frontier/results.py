"""The results of Frontier's jobs as Python objects over the documents the command line writes.

Every object keeps its document (``.document``, a dict) and gives it back as text with ``.to_json()``; the
attributes are views of it with numpy arrays where there are numbers in rows.
"""

import csv
import io
import json

import numpy as np


class Patch:
    """One Taylor patch U(a) = sum_k a^k U_k on [0, a_max] (a Pade patch: U_0 + N(a) / Q(a)).

    ``kind`` is series, step or bridge; ``coefficients`` has one row per order k, one column per unknown.
    """

    def __init__(self, doc):
        self.kind = doc["kind"]
        self.a_max = float(doc["a_max"])
        self.coefficients = np.array(doc["coefficients"], dtype=float)
        pade = doc.get("pade")
        self.numerator = None if pade is None else np.array(pade["numerator"], dtype=float)
        self.denominator = None if pade is None else np.array(pade["denominator"], dtype=float)

    def __call__(self, a):
        """U at the parameter values ``a`` (a number, or an array of them: one row each)."""
        a = np.asarray(a, dtype=float)
        if self.numerator is None:
            return _horner(self.coefficients, a)
        return self.coefficients[0] + _horner(self.numerator, a) / _horner(self.denominator[:, None], a)

    def __repr__(self):
        return f"Patch({self.kind}, order {len(self.coefficients) - 1}, a_max {self.a_max:.3g})"


def _horner(rows, a):
    """sum_k a^k rows[k], for a scalar or an array of parameter values (one result row each)."""
    out = np.zeros(np.shape(a) + rows.shape[1:])
    for row in rows[::-1]:
        out = out * (a[..., None] if np.ndim(a) else a) + row
    return out


class Piece:
    """A stretch of a branch between two crossings, classified: ``kind`` is outer (on the workspace's
    boundary), interior (a barrier inside it) or point; ``samples`` one row of U each, ``plane`` the same
    points in the slice's plane (slices only, else the first two columns of ``samples``)."""

    def __init__(self, doc):
        self.kind = doc["kind"]
        self.s_begin = float(doc["s_begin"])
        self.s_end = float(doc["s_end"])
        self.samples = np.array(doc["samples"], dtype=float)
        self.plane = np.array(doc["plane"], dtype=float) if "plane" in doc else self.samples[:, :2]

    def __repr__(self):
        return f"Piece({self.kind}, s {self.s_begin:.4g}..{self.s_end:.4g}, {len(self.samples)} samples)"


class Branch:
    """One traced branch: ``samples`` (one row of U each, at most the sample spacing apart, from
    branches.csv), ``s`` their arclengths, ``patches``, ``pieces``, ``points`` (ids), and why it ``end``-ed."""

    def __init__(self, doc, s, samples):
        self.id = doc["id"]
        self.end = doc["end"]
        self.message = doc.get("message", "")
        self.length = float(doc["length"])
        self.points = list(doc["points"])
        self.patches = [Patch(p) for p in doc["patches"]]
        self.pieces = [Piece(p) for p in doc["pieces"]]
        self.s = s
        self.samples = samples

    def __repr__(self):
        return f"Branch({self.id}, {len(self.patches)} patches, {len(self.pieces)} pieces, {self.end})"


class Point:
    """A point of the graph: a bifurcation, a degenerate point or an end; ``U`` its unknowns."""

    def __init__(self, doc):
        self.id = doc["id"]
        self.type = doc["type"]
        self.U = np.array(doc["U"], dtype=float)
        self.corank = doc.get("corank")
        self.branches_through = doc.get("branches_through")
        self.mirror_of = doc.get("mirror_of")

    def __repr__(self):
        return f"Point({self.id}, {self.type}, U[:2] = {self.U[:2]})"


class Loop:
    """A closed loop of the workspace's boundary: ``kind`` outer or hole, ``outline`` (n, 2) in the plane."""

    def __init__(self, doc):
        self.kind = doc["kind"]
        self.outline = np.array(doc["outline"], dtype=float).reshape(-1, 2)
        self.signed_area = float(doc["signed_area"])

    def __repr__(self):
        return f"Loop({self.kind}, {len(self.outline)} points, signed area {self.signed_area:.9g})"


def _branch_samples(csv_text, count, width):
    """The rows of branches.csv grouped by branch: (s, U samples) for each of `count` branches."""
    rows = np.loadtxt(io.StringIO(csv_text), delimiter=",", skiprows=1, ndmin=2)
    out = []
    for b in range(count):
        mine = rows[rows[:, 0] == b] if rows.size else np.zeros((0, width + 2))
        out.append((mine[:, 1].copy(), mine[:, 2:].copy()))
    return out


class Boundary:
    """The boundary of a planar workspace, or of one slice of a spatial one: ``frontier boundary``'s
    boundary.json (``.document``) with its branches.csv (the branches' ``.samples``)."""

    def __init__(self, json_text, csv_text):
        self._json = json_text
        self.document = json.loads(json_text)
        d = self.document
        self.mechanism = d["mechanism"]["name"]
        self.parameters = dict(d["parameters"])
        self.unknowns = list(d["mechanism"]["unknowns"])
        self.slice = d.get("slice")
        self.notes = list(d["notes"])
        self.reason = d.get("failure", "")
        self.complete = not self.reason
        self.points = [Point(p) for p in d["points"]]
        samples = _branch_samples(csv_text, len(d["branches"]), len(self.unknowns))
        self.branches = [Branch(b, s, u) for b, (s, u) in zip(d["branches"], samples)]
        workspace = d.get("workspace")
        self.area = None if workspace is None else float(workspace["area"])
        self.loops = [] if workspace is None else [Loop(l) for l in workspace["loops"]]
        self.sensitivities = None if workspace is None else workspace.get("sensitivities")
        self.max_residual = float(d["stats"]["max_residual"])
        self.residual_bound = float(d["settings"]["residual_bound"])

    @property
    def pieces(self):
        """Every piece of every branch, in order."""
        return [p for b in self.branches for p in b.pieces]

    def to_json(self):
        """The document as `frontier boundary` writes it (boundary.json)."""
        return self._json

    def plot(self, ax=None, **options):
        """Draws the boundary in the style of the paper's Fig. 2 on `ax` (a new figure's when None)."""
        from . import plotting

        return plotting.plot_boundary(self, ax=ax, **options)

    def __repr__(self):
        area = "no area" if self.area is None else f"area {self.area:.9g}"
        where = f" at {self.slice['label']}" if self.slice else ""
        state = "" if self.complete else ", incomplete"
        return f"Boundary({self.mechanism}{where}: {len(self.branches)} branches, {area}{state})"


class Surface:
    """The boundary surface of a spatial workspace: ``frontier surface``'s surface.json (``.document``),
    the outer mesh (``vertices`` (n, 3), ``triangles`` (m, 3), counter-clockwise seen from outside) and the
    interior sheets (``interior_vertices``, ``interior_triangles``)."""

    def __init__(self, json_text, vertices, triangles, interior_vertices, interior_triangles):
        self._json = json_text
        self.document = json.loads(json_text)
        d = self.document
        self.vertices, self.triangles = vertices, triangles
        self.interior_vertices, self.interior_triangles = interior_vertices, interior_triangles
        self.volume = d.get("volume")
        self.volume_error = d.get("volume_error")
        self.mesh_volume = d.get("mesh_volume")
        self.mesh_error = d.get("mesh_error")
        self.mesh_tolerance = d.get("mesh_tolerance")
        self.sensitivities = d.get("volume_sensitivities")
        self.notes = list(d.get("notes", []))
        self.reason = "\n".join(d.get("failures", []))
        self.complete = not self.reason

    def to_json(self):
        """The document as `frontier surface` writes it (surface.json)."""
        return self._json

    def plot(self, ax=None, **options):
        """Draws the outer surface (and the interior sheets, lighter) on a 3-D `ax`."""
        from . import plotting

        return plotting.plot_surface(self, ax=ax, **options)

    def __repr__(self):
        volume = "" if self.volume is None else f", volume {self.volume:.9g}"
        return f"Surface({len(self.vertices)} vertices, {len(self.triangles)} triangles{volume})"


class Sweep:
    """A grid of designs: ``frontier sweep``'s sweep.csv, one row per design. ``columns`` maps each column
    name to a numpy array (the text columns, status and message, to lists); ``rows`` is one dict per
    design; ``measure`` is area or volume, the column ``values`` gives."""

    TEXT_COLUMNS = ("status", "message")

    def __init__(self, csv_text, axes):
        self._csv = csv_text
        self.axes = axes
        names = next(csv.reader(io.StringIO(csv_text)))
        self.measure = "area" if "area" in names else "volume"
        self.rows = list(csv.DictReader(io.StringIO(csv_text)))
        for r in self.rows:
            for name in names:
                if name not in self.TEXT_COLUMNS:
                    r[name] = float(r[name]) if r[name] != "" else float("nan")
        self.columns = {}
        for name in names:
            values = [r[name] for r in self.rows]
            self.columns[name] = values if name in self.TEXT_COLUMNS else np.array(values, dtype=float)

    @property
    def values(self):
        """The measure (area or volume) of every design."""
        return self.columns[self.measure]

    @property
    def complete(self):
        return all(s == "ok" for s in self.columns.get("status", []))

    def to_csv(self):
        """The table as `frontier sweep` writes it (sweep.csv)."""
        return self._csv

    def plot(self, ax=None, **options):
        """The measure against the one varying parameter, or a colour map over the first two."""
        from . import plotting

        return plotting.plot_sweep(self, ax=ax, **options)

    def __repr__(self):
        return f"Sweep({len(self.rows)} designs of {self.measure})"


class Optimum:
    """The best design found: ``frontier optimize``'s optimize.json (``.document``)."""

    def __init__(self, json_text):
        self._json = json_text
        self.document = json.loads(json_text)
        d = self.document
        self.measure = d["maximize"]
        self.parameters = dict(d["parameters"])
        self.value = float(d[self.measure])
        self.sensitivities = dict(d["sensitivities"])
        self.iterations = d["iterations"]
        self.history = list(d["history"])
        self.status = d["status"]
        self.complete = bool(d["complete"])
        self.reason = "" if self.complete else self.status

    def to_json(self):
        """The document as `frontier optimize` writes it (optimize.json)."""
        return self._json

    def __repr__(self):
        at = ", ".join(f"{k}={v:.6g}" for k, v in self.parameters.items())
        return f"Optimum({self.measure} {self.value:.9g} at {at}; {self.status})"
