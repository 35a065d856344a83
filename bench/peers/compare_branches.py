#!/usr/bin/python3
"""compare_branches.py: is every branch AUTO-07p finds also found by Frontier? (issue 6)

Reads AUTO's points (points.csv written by bench/peers/auto07p/analyze.py: every continuation step of every
AUTO run, with the distinct edge and branch ("curve") analyze.py put it on) and Frontier's samples
(branches.csv written by `frontier boundary NAME --out DIR`: branch, s, then every unknown), maps both to
physical identity (the joint variables through sin v: theta = pi/3 sin v for the RRR arm, so v and pi - v
coincide; xi up to its sign) and measures, for every point of AUTO, its distance to Frontier's curves.

Frontier's samples are 0.01 x scale apart: a chord between two of them is off the curve by up to ~1e-3, far
above the tolerance, so the distance is measured to Frontier's curve itself, rebuilt between the samples by
Lagrange interpolation in s through the 6 nearest samples of the branch (error ~ h^6, about 1e-10 here): the
nearest sample segments are found by a grid, then the foot of the point on the interpolant by Gauss-Newton.

The tolerance, 1e-6 x scale (scale: the diagonal of the bounding box of Frontier's end-effector samples):
AUTO's points solve the system to 5e-11 (3e-15 for the points it computes itself, 4.7e-11 at the
11-digit restarts), Frontier's samples to its bound 1e-10, which puts each within ~1e-10/sigma_min of the
true curve where the Jacobian is well conditioned; near a simple branch point, where sigma_min -> 0, a
residual r allows a distance up to ~sqrt(r) ~ 1e-5 along the degenerate direction, and AUTO locates branch
points to sigma_min <= 1.8e-8. 1e-6 x scale (~1e-5 for RRR) is above all of these and far below the
distance between distinct branches (at least a step, ~1e-2, away from the branch points).

An AUTO branch is what analyze.py calls one: a distinct smooth curve through its edges (column "curve");
points on no edge (curve -1: open pieces) form one more group, checked the same way. A branch is matched if
every one of its points is within the tolerance.

The converse is information, not a failure: the arcs of Frontier's branches (maximal runs of consecutive
samples) that no AUTO run passes near (within the chord error of AUTO's own steps, a quarter of the step, or
1e-6 x scale).

Prints one JSON object; exits 1 if an AUTO branch is not found by Frontier, 2 on bad input.
Pure Python (Debian's /usr/bin/python3; numpy is not installed here).
"""
import argparse
import csv
import json
import math
import sys


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise SystemExit("compare_branches: %s is empty" % path)
    return rows[0], rows[1:]


class Layout:
    """Which unknowns are joint variables (identity through sin) and which are the multipliers xi."""

    def __init__(self, names):
        self.names = names
        self.v = [k for k, n in enumerate(names) if n.startswith("v")]
        self.xi = [k for k, n in enumerate(names) if n.startswith("xi")]
        if not self.v or not self.xi or self.xi != list(range(self.xi[0], len(names))):
            raise SystemExit("compare_branches: cannot tell v and xi apart in %s" % names)
        self.u = [k for k in range(len(names)) if k not in self.v and k not in self.xi]

    def identity(self, x):
        return [math.sin(c) if k in self.v else c for k, c in enumerate(x)]

    def identity_derivative(self, x, dx):
        return [math.cos(c) * d if k in self.v else d for k, (c, d) in enumerate(zip(x, dx))]

    def flip(self, y):
        k0 = self.xi[0]
        return y[:k0] + [-c for c in y[k0:]]


def nearest_image(layout, x, ref):
    """The image of x under v_j -> pi - v_j (+ 2 pi k) and xi -> -xi nearest to ref, in the unknowns."""
    out = list(x)
    for k in layout.v:
        candidates = [x[k], math.pi - x[k]]
        out[k] = min((c + 2 * math.pi * round((ref[k] - c) / (2 * math.pi)) for c in candidates),
                     key=lambda c: abs(c - ref[k]))
    k0 = layout.xi[0]
    if dist(out[k0:], ref[k0:]) > dist([-c for c in out[k0:]], ref[k0:]):
        out[k0:] = [-c for c in out[k0:]]
    return out


def dist(a, b):
    return math.sqrt(sum((p - q) ** 2 for p, q in zip(a, b)))


def segment_foot(p, a, b):
    ab = [q - r for q, r in zip(b, a)]
    n2 = sum(c * c for c in ab)
    t = 0.0 if n2 == 0.0 else max(0.0, min(1.0, sum((q - r) * c for q, r, c in zip(p, a, ab)) / n2))
    return dist(p, [r + t * c for r, c in zip(a, ab)]), t


class Grid:
    """Segments of polylines in a uniform grid over identity space."""

    def __init__(self, cell):
        self.cell = cell
        self.cells = {}

    def _keys(self, lo, hi):
        keys = [()]
        for l, h in zip(lo, hi):
            keys = [k + (i,) for k in keys for i in range(int(math.floor(l / self.cell)),
                                                         int(math.floor(h / self.cell)) + 1)]
        return keys

    def add(self, a, b, payload):
        entry = (a, b, payload)  # one object in every cell it touches: near() yields it once
        for key in self._keys([min(p, q) for p, q in zip(a, b)], [max(p, q) for p, q in zip(a, b)]):
            self.cells.setdefault(key, []).append(entry)

    def near(self, p, radius):
        seen = set()
        for key in self._keys([c - radius for c in p], [c + radius for c in p]):
            for entry in self.cells.get(key, ()):
                if id(entry) not in seen:
                    seen.add(id(entry))
                    yield entry


def lagrange(ss, xs, s):
    """Value and derivative at s of the polynomial through (ss[k], xs[k])."""
    n, dim = len(ss), len(xs[0])
    value, deriv = [0.0] * dim, [0.0] * dim
    for k in range(n):
        w, dw = 1.0, 0.0
        for m in range(n):
            if m == k:
                continue
            f = (s - ss[m]) / (ss[k] - ss[m])
            dw = dw * f + w / (ss[k] - ss[m])
            w *= f
        for c in range(dim):
            value[c] += w * xs[k][c]
            deriv[c] += dw * xs[k][c]
    return value, deriv


class FrontierCurves:
    def __init__(self, header, rows, cell):
        self.layout = Layout(header[2:])
        self.branches = {}
        for row in rows:
            self.branches.setdefault(int(row[0]), []).append((float(row[1]), [float(c) for c in row[2:]]))
        self.grid = Grid(cell)
        self.ids = {}
        for b, samples in self.branches.items():
            samples.sort(key=lambda t: t[0])
            ys = [self.layout.identity(x) for _, x in samples]
            self.ids[b] = ys
            for i in range(len(ys) - 1):
                self.grid.add(ys[i], ys[i + 1], (b, i))
        us = [[x[k] for k in self.layout.u] for samples in self.branches.values() for _, x in samples]
        self.scale = math.sqrt(sum((max(u[k] for u in us) - min(u[k] for u in us)) ** 2
                                   for k in range(len(self.layout.u))))

    def foot_on_interpolant(self, p, b, i):
        """Distance from the identity p to branch b's curve near its segment i (samples i, i+1)."""
        samples = self.branches[b]
        lo = max(0, min(i - 2, len(samples) - 6))
        window = samples[lo:lo + 6]
        ss = [s for s, _ in window]
        xs = [x for _, x in window]
        d0, t = segment_foot(p, self.ids[b][i], self.ids[b][i + 1])
        s = samples[i][0] + t * (samples[i + 1][0] - samples[i][0])
        s_min, s_max = ss[0], ss[-1]
        best, best_x = d0, None
        for _ in range(8):  # Gauss-Newton on |Y(s) - p|^2
            x, dx = lagrange(ss, xs, s)
            y, dy = self.layout.identity(x), self.layout.identity_derivative(x, dx)
            d = dist(y, p)
            if d < best or best_x is None:
                best, best_x = min(best, d), x
            n2 = sum(c * c for c in dy)
            if n2 == 0.0:
                break
            step = sum((q - r) * c for q, r, c in zip(p, y, dy)) / n2
            s = max(s_min, min(s_max, s + step))
            if abs(step) < 1e-15 * max(1.0, abs(s)):
                x, _ = lagrange(ss, xs, s)
                d = dist(self.layout.identity(x), p)
                if d < best:
                    best, best_x = d, x
                break
        return best, best_x

    def distance(self, y, coarse):
        """The candidates for the distance from the identity y (either sign of xi) to Frontier's interpolated
        curves, nearest first: (distance, branch, interpolated point in the unknowns)."""
        found = []
        for candidate in (y, self.layout.flip(y)):
            near = []
            for a, b, (branch, i) in self.grid.near(candidate, coarse):
                d, _ = segment_foot(candidate, a, b)
                if d <= coarse:
                    near.append((d, branch, i))
            near.sort()
            for d, branch, i in near[:12]:
                fine, x = self.foot_on_interpolant(candidate, branch, i)
                found.append((fine, branch, x))
        found.sort(key=lambda t: t[0])
        best_per_branch, seen = [], set()
        for entry in found:
            if entry[1] not in seen:
                seen.add(entry[1])
                best_per_branch.append(entry)
        return best_per_branch or [(math.inf, None, None)]


# ------------------------------------------------------------------ the boundary system, for the corrector
def rrr_residual(x):
    """The RRR boundary system of mechanisms/rrr.cpp (l = (4, 2, 1), theta = pi/3 sin v): RW, (R_v)^T xi,
    xi.xi - 1 (the same equations as bench/peers/auto07p/rrr.f90)."""
    u1, u2, v1, v2, v3, xi1, xi2 = x
    r = math.pi / 3
    t1 = r * math.sin(v1)
    t2 = t1 + r * math.sin(v2)
    t3 = t2 + r * math.sin(v3)
    links, t = (4.0, 2.0, 1.0), (t1, t2, t3)
    S = [sum(links[i] * math.sin(t[i]) for i in range(j, 3)) for j in range(3)]
    C = [sum(links[i] * math.cos(t[i]) for i in range(j, 3)) for j in range(3)]
    c = [r * math.cos(v) for v in (v1, v2, v3)]
    return [u1 - C[0], u2 - S[0]] + [c[j] * (xi1 * S[j] - xi2 * C[j]) for j in range(3)] + [xi1 ** 2 + xi2 ** 2 - 1]


SYSTEMS = {"rrr": rrr_residual}


def solve(a, b):
    """a x = b, Gaussian elimination with partial pivoting (small dense systems)."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for k in range(n):
        p = max(range(k, n), key=lambda i: abs(m[i][k]))
        m[k], m[p] = m[p], m[k]
        if m[k][k] == 0.0:
            raise ZeroDivisionError
        for i in range(k + 1, n):
            f = m[i][k] / m[k][k]
            for j in range(k, n + 1):
                m[i][j] -= f * m[k][j]
    x = [0.0] * n
    for i in range(n - 1, -1, -1):
        x[i] = (m[i][n] - sum(m[i][j] * x[j] for j in range(i + 1, n))) / m[i][i]
    return x


def jacobian(residual, x, h=1e-7):
    cols = []
    for k in range(len(x)):
        xp, xm = x[:], x[:]
        xp[k] += h
        xm[k] -= h
        rp, rm = residual(xp), residual(xm)
        cols.append([(p - q) / (2 * h) for p, q in zip(rp, rm)])
    return [[cols[k][i] for k in range(len(x))] for i in range(len(cols[0]))]


def min_norm_step(J, r):
    """J^T (J J^T)^-1 r: the smallest step that zeroes the linearized residual."""
    JJt = [[sum(a * b for a, b in zip(ri, rj)) for rj in J] for ri in J]
    y = solve(JJt, r)
    return [sum(J[i][k] * y[i] for i in range(len(J))) for k in range(len(J[0]))]


def corrected_distance(residual, layout, p_x, x0, radius):
    """Distance from the AUTO point p_x to the solution curve near x0 (a point of Frontier's interpolant):
    x0 is corrected onto the curve (min-norm Newton), moved along the curve to the foot of p_x, corrected
    again. Returns None if the first correction is longer than radius, the foot is further than 10 radius
    from x0, or Newton fails (then the interpolant decides)."""
    x = x0[:]
    try:
        for round_no in range(4):
            for _ in range(6):  # onto the curve
                r = residual(x)
                if max(abs(c) for c in r) < 1e-13:
                    break
                step = min_norm_step(jacobian(residual, x), r)
                x = [a - b for a, b in zip(x, step)]
            if round_no == 0 and dist(x, x0) > radius:
                return None  # the interpolant was not near this curve
            # along the curve, to the foot of p_x: the tangent is the part of (p_x - x) the Jacobian does not see
            d = [a - b for a, b in zip(p_x, x)]
            J = jacobian(residual, x)
            normal = min_norm_step(J, [sum(a * b for a, b in zip(row, d)) for row in J])
            x = [a + b - c for a, b, c in zip(x, d, normal)]
        for _ in range(6):
            r = residual(x)
            if max(abs(c) for c in r) < 1e-13:
                break
            x = [a - b for a, b in zip(x, min_norm_step(jacobian(residual, x), r))]
    except ZeroDivisionError:
        return None
    # the foot must stay within the few samples around x0 (the window of the interpolant)
    if dist(x, x0) > 10 * radius or max(abs(c) for c in residual(x)) > 1e-12:
        return None
    return dist(layout.identity(x), layout.identity(p_x))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("auto_points", help="points.csv of analyze.py (bench/peers/auto07p/run --csv-dir)")
    parser.add_argument("frontier_branches", help="branches.csv of `frontier boundary NAME --out DIR`")
    parser.add_argument("--relative-tolerance", type=float, default=1e-6, help="tolerance / workspace scale")
    parser.add_argument("--system", choices=sorted(SYSTEMS) + ["none"], default="rrr",
                        help="the boundary system, for the corrector where the interpolant is not accurate enough")
    args = parser.parse_args()

    f_header, f_rows = read_table(args.frontier_branches)
    a_header, a_rows = read_table(args.auto_points)
    frontier = FrontierCurves(f_header, f_rows, 0.25)
    layout = frontier.layout
    n = len(layout.names)
    # AUTO's columns: branch (its run), the unknowns in the same order, point, type, edge, curve
    if len(a_header) != n + 5:
        print("compare_branches: %s has %d unknowns, %s has %d" % (args.auto_points, len(a_header) - 5,
                                                                   args.frontier_branches, n), file=sys.stderr)
        return 2
    tolerance = args.relative_tolerance * frontier.scale
    # candidate segments within this (absolute, identity space): above the chord error of Frontier's samples,
    # ~ curvature x spacing^2 / 8 <= 1e-3 here, and small enough to keep the grid look-up to a few cells
    coarse = 0.02

    groups = {}
    auto_runs = {}
    labels = {}
    for row in a_rows:
        x = [float(c) for c in row[1:1 + n]]
        curve = int(row[-1])
        groups.setdefault(curve, []).append(x)
        labels.setdefault(curve, []).append("run %s point %s %s" % (row[0], row[1 + n], row[2 + n]))
        auto_runs.setdefault(int(row[0]), []).append(x)

    per_branch = []
    worst_overall = 0.0
    corrected = 0
    residual = None if args.system == "none" else SYSTEMS[args.system]
    for curve in sorted(groups):
        worst, worst_label, frontier_branches, missed, examples = 0.0, "", set(), 0, []
        for x, label in zip(groups[curve], labels[curve]):
            candidates = frontier.distance(layout.identity(x), coarse)
            d, b, _ = candidates[0]
            if d > 1e-3 * tolerance and residual is not None:
                # Between two samples 0.01 x scale apart, near a branch end where the curve turns fast
                # (v -> +-pi/2), the interpolant is off Frontier's patch by up to ~5e-4: correct it onto the
                # curve Frontier traced (its patches solve the system to 1e-10) and measure there, from the
                # nearest point of each of the 3 nearest Frontier branches. The AUTO point is first brought
                # to its mirror image (v -> pi - v, xi -> -xi) in Frontier's chart.
                for d_interp, b_c, x_frontier in candidates[:3]:
                    if x_frontier is None or d_interp > 2e-3:
                        continue
                    dc = corrected_distance(residual, layout, nearest_image(layout, x, x_frontier), x_frontier, 5e-3)
                    if dc is not None and dc < d:
                        d, b = dc, b_c
                        corrected += 1
                        break
            if d > worst:
                worst, worst_label = d, label.strip()
            if d <= tolerance:
                frontier_branches.add(b)
            else:
                missed += 1
                if len(examples) < 5:
                    examples.append(dict(point=label.strip(), distance=d, nearest_frontier_branch=b, x=x))
        worst_overall = max(worst_overall, worst)
        per_branch.append(dict(auto_branch=curve, points=len(groups[curve]), worst_distance=worst, worst_point=worst_label,
                               points_missed=missed, matched=missed == 0, missed_examples=examples,
                               frontier_branches=sorted(frontier_branches)))
    real = [b for b in per_branch if b["auto_branch"] >= 0]
    open_pieces = [b for b in per_branch if b["auto_branch"] < 0]

    # The converse: Frontier's samples that no AUTO run passes near.
    grid = Grid(0.25)
    for xs in auto_runs.values():
        ys = [layout.identity(x) for x in xs]
        for a, b in zip(ys, ys[1:]):
            grid.add(a, b, None)

    def covered(y):
        for candidate in (y, layout.flip(y)):
            for a, b, _ in grid.near(candidate, 0.02):
                d, _ = segment_foot(candidate, a, b)
                if d <= max(tolerance, 0.25 * dist(a, b)):
                    return True
        return False

    frontier_report, arcs_not_found = [], []
    for branch, samples in sorted(frontier.branches.items()):
        ys = frontier.ids[branch]
        flags = [covered(y) for y in ys]
        arc = None
        for (s, _), ok in zip(samples + [(None, None)], flags + [True]):
            if not ok and arc is None:
                arc = [s, s, 0]
            if not ok:
                arc[1], arc[2] = s, arc[2] + 1
            elif arc is not None:
                if arc[2] >= 2:  # one sample alone is a gap in AUTO's chords, not an arc
                    arcs_not_found.append(dict(frontier_branch=branch, s_from=arc[0], s_to=arc[1], samples=arc[2]))
                arc = None
        frontier_report.append(dict(frontier_branch=branch, samples=len(ys),
                                    samples_covered_by_auto=sum(flags), found_by_auto=any(flags)))

    matched = sum(1 for b in real if b["matched"])
    result = dict(
        tolerance=tolerance, workspace_scale=frontier.scale, relative_tolerance=args.relative_tolerance,
        auto_branches=len(real), auto_branches_matched=matched,
        auto_open_pieces_points=sum(b["points"] for b in open_pieces),
        auto_open_pieces_matched=all(b["matched"] for b in open_pieces),
        auto_points=sum(b["points"] for b in per_branch),
        auto_points_measured_with_corrector=corrected,
        worst_distance=worst_overall,
        frontier_branches=len(frontier.branches),
        frontier_branches_not_found_by_auto=[b["frontier_branch"] for b in frontier_report if not b["found_by_auto"]],
        frontier_arcs_not_found_by_auto=arcs_not_found,
        per_auto_branch=per_branch,
        per_frontier_branch=frontier_report,
    )
    json.dump(result, sys.stdout, indent=1)
    sys.stdout.write("\n")
    print("AUTO branches also found by Frontier: %d/%d (worst distance %.2e, tolerance %.2e)"
          % (matched, len(real), worst_overall, tolerance), file=sys.stderr)
    ok = matched == len(real) and all(b["matched"] for b in open_pieces)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
