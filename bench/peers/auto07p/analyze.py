#!/usr/bin/env python3
"""analyze.py: the figures of an AUTO-07p run of the RRR boundary graph (the JSON written by driver.py).

AUTO's unit of work is a run: one branch, in one direction, from a start until NMX, UZSTOP or a failure.
Runs overlap (a branch switch at a branch point that was found on the other branch retraces it, a run
past pi/2 retraces its mirror image, a run around a closed curve goes round more than once) and a run can
change curve at a branch point it passes (AUTO's "branch jumping"). So the runs are counted as they are,
and the distinct geometry is rebuilt from their points, with nothing known in advance about the answer:

- nodes: the start point and every branch point AUTO reported, one per physical identity
  (u, sin v, xi up to sign; theta_j = pi/3 sin v_j makes v_j and pi - v_j the same configuration);
- pieces: every run cut where it is at a node (a point AUTO labelled) or passes one (a segment of the run
  goes through a node within the chord error of its step);
- edges: the pieces between two nodes, kept once per pair of nodes and course (midpoint);
- branches: the smooth curves through the edges, found by pairing at every node the edge ends whose
  tangents are opposite (a simple branch point joins two curves: four ends in two opposite pairs; where a
  joint variable reaches a limit, v_j = +-pi/2, its curve ends in its own mirror image: one end, unpaired);
- pieces that are not between two nodes (the ends of runs) and lie off every edge are counted apart:
  parts of the graph AUTO traced only partly.

It also evaluates the boundary residual of every point with the independent evaluator (residual.cpp,
Frontier's generated code) and writes the points as CSV. Prints the summary as JSON.
"""
import argparse
import json
import math
import os
import subprocess
import sys

TY_BP = 1
TYPE_NAMES = {0: "", 1: "BP", 2: "LP", 3: "HB", 4: "RG", -4: "UZ", 9: "EP", -9: "MX"}


# ------------------------------------------------------------------------------------------------ identity
# Where the joint variables v and the multipliers xi are among the unknowns, per problem (driver.py's
# PROBLEMS); set from the runs' settings in main().
LAYOUTS = {"rrr": dict(nx=7, v=(2, 3, 4), xi=(5, 6)), "orthoglide": dict(nx=9, v=(3, 4, 5), xi=(6, 7, 8))}
NX, V, XI0 = 7, (2, 3, 4), 5


def set_problem(name):
    global NX, V, XI0
    layout = LAYOUTS[name]
    NX, V, XI0 = layout["nx"], layout["v"], layout["xi"][0]


def identity(x):
    """Physical identity of X = (u, v, xi) (RRR: (u1, u2, v1, v2, v3, xi1, xi2)): the joint variables enter
    through sin v."""
    return tuple(math.sin(c) if k in V else c for k, c in enumerate(x))


def flip(y):
    """The same identity with -xi."""
    return tuple(y[:XI0]) + tuple(-c for c in y[XI0:])


def dist(a, b):
    return math.sqrt(sum((p - q) ** 2 for p, q in zip(a, b)))


def idist(a, b):
    """Distance of two identities, xi up to its sign."""
    return min(dist(a, b), dist(a, flip(b)))


def segment_distance(p, a, b):
    """Distance from p to the segment [a, b] and the parameter of the closest point."""
    ab = [q - r for q, r in zip(b, a)]
    n2 = sum(c * c for c in ab)
    t = 0.0 if n2 == 0.0 else max(0.0, min(1.0, sum((q - r) * c for q, r, c in zip(p, a, ab)) / n2))
    closest = [r + t * c for r, c in zip(a, ab)]
    return dist(p, closest), t


class SegmentIndex:
    """A uniform grid over identity space: for a point, the segments of polylines that may be near it."""

    def __init__(self, cell):
        self.cell = cell
        self.cells = {}

    def _keys(self, lo, hi):
        ranges = [range(int(math.floor(l / self.cell)), int(math.floor(h / self.cell)) + 1) for l, h in zip(lo, hi)]
        keys = [()]
        for r in ranges:
            keys = [k + (i,) for k in keys for i in r]
        return keys

    def add(self, a, b, payload):
        lo = [min(p, q) for p, q in zip(a, b)]
        hi = [max(p, q) for p, q in zip(a, b)]
        for key in self._keys(lo, hi):
            self.cells.setdefault(key, []).append((a, b, payload))

    def near(self, p, radius):
        seen = set()
        for key in self._keys([c - radius for c in p], [c + radius for c in p]):
            for entry in self.cells.get(key, ()):
                if id(entry) not in seen:
                    seen.add(id(entry))
                    yield entry


def on_polyline(index, y, floor):
    """The payload of an indexed segment that the identity y lies on, or None: on means within the chord
    error (a quarter of the segment length, which bounds the sag of a chord of the curve for curvature
    times step up to 2) or within floor."""
    best = None
    for candidate in (y, flip(y)):
        # the point can be off its chord's bounding box by the sag, so look a little around it
        for a, b, payload in index.near(candidate, 0.05):
            d, _ = segment_distance(candidate, a, b)
            if d <= max(floor, 0.25 * dist(a, b)) and (best is None or d < best[0]):
                best = (d, payload)
    return None if best is None else best[1]


# ------------------------------------------------------------------------------------------------ tangents
def chart_direction(x_end, x_next, x_node):
    """Unit direction from x_end towards x_next, moved into the chart of the node's representative x_node.

    x_end is the node in some image of the symmetries (v_j -> v_j + 2 pi k, v_j -> pi - v_j, xi -> -xi);
    the image that brings it onto x_node decides the signs of the v_j and xi components. A v_j at a joint
    limit (cos v_j ~ 0) is fixed by both maps: its sign is ambiguous, flagged with None."""
    d = [q - p for p, q in zip(x_end, x_next)]
    signs = []
    for j in V:
        v, vn = x_end[j], x_node[j]
        shift = lambda w: abs(math.remainder(w - vn, 2 * math.pi))  # noqa: E731
        same, mirrored = shift(v), shift(math.pi - v)
        if abs(math.cos(vn)) < 1e-3:
            signs.append(None)
        else:
            signs.append(1.0 if same <= mirrored else -1.0)
    s_xi = 1.0 if dist(x_end[XI0:], x_node[XI0:]) <= dist(x_end[XI0:], [-c for c in x_node[XI0:]]) else -1.0
    out = list(d[:V[0]]) + [d[k] * (signs[j] if signs[j] is not None else 1.0) for j, k in enumerate(V)]
    out += [c * s_xi for c in d[XI0:]]
    norm = math.sqrt(sum(c * c for c in out)) or 1.0
    return [c / norm for c in out], [V[j] for j in range(len(V)) if signs[j] is None]


def opposite_score(end_a, end_b):
    """Cosine of the angle between two edge ends at a node; -1 when they leave along one line in opposite
    senses. Components whose sign the chart cannot tell count with the sign that favours opposition."""
    (da, amb_a), (db, amb_b) = end_a, end_b
    ambiguous = set(amb_a) | set(amb_b)
    total = 0.0
    for k in range(NX):
        if k in ambiguous:
            total -= abs(da[k] * db[k])
        else:
            total += da[k] * db[k]
    return total


# ------------------------------------------------------------------------------------------------ analysis
def analyze(data, node_tolerance, pair_cosine, corner_degrees):
    runs = [r for r in data["runs"] if not r["failed"] and len(r["points"]) >= 1]
    seed = next(r["points"][0] for r in data["runs"] if r["kind"] == "seed" and r["points"])

    # Nodes: the start point, then every branch point AUTO labelled, once per identity.
    nodes = [dict(kind="seed", x=seed, y=identity(seed), labelled=0, passed=0)]
    for run in runs:
        for x, ty in zip(run["points"], run["types"]):
            if ty != TY_BP:
                continue
            y = identity(x)
            if not any(idist(y, n["y"]) < node_tolerance for n in nodes if n["kind"] == "bp"):
                nodes.append(dict(kind="bp", x=x, y=y, labelled=0, passed=0))

    def node_at(y):
        # u is the same under every symmetry: a cheap first filter before the distance up to the sign of xi
        close = [k for k, n in enumerate(nodes)
                 if abs(y[0] - n["y"][0]) < node_tolerance and abs(y[1] - n["y"][1]) < node_tolerance]
        if not close:
            return None
        best = min(close, key=lambda k: idist(y, nodes[k]["y"]))
        return best if idist(y, nodes[best]["y"]) < node_tolerance else None

    # Pieces: cut every run at the nodes it is at or passes.
    pieces = []  # dict(run, xs (raw points), start_node, end_node)
    for run_id, run in enumerate(runs):
        xs = run["points"]
        ys = [identity(x) for x in xs]
        cuts = []  # (position along the run, node, raw point there)
        for i, y in enumerate(ys):
            k = node_at(y)
            if k is not None:
                cuts.append((float(i), k, xs[i]))
        at_point = {(int(c[0]), c[1]) for c in cuts}
        for i in range(len(ys) - 1):
            a, b = ys[i], ys[i + 1]
            h = dist(a, b)
            reach = max(node_tolerance, 0.05 * h)
            lo = [min(p, q) - reach for p, q in zip(a, b)]
            hi = [max(p, q) + reach for p, q in zip(a, b)]
            for k, n in enumerate(nodes):
                if (i, k) in at_point or (i + 1, k) in at_point:
                    continue
                for target in (n["y"], flip(n["y"])):
                    if any(c < l or c > u for c, l, u in zip(target, lo, hi)):
                        continue  # outside the box around the segment: cannot be within reach
                    d, t = segment_distance(target, a, b)
                    if 0.0 < t < 1.0 and d <= reach:
                        x = [p + t * (q - p) for p, q in zip(xs[i], xs[i + 1])]
                        cuts.append((i + t, k, x))
                        break
        # A run can also change curve at a branch point without labelling it (AUTO's branch jumping: the
        # sign of its test function is the same before and after): the run then turns a corner within one
        # step of the node. Corners are measured in the run's own coordinates, where the run is continuous
        # (in identity space a smooth pass of v_j through pi/2 folds back on itself).
        for i in range(1, len(xs) - 1):
            back = [q - p for p, q in zip(xs[i - 1], xs[i])]
            ahead = [q - p for p, q in zip(xs[i], xs[i + 1])]
            nb, na = math.sqrt(sum(c * c for c in back)), math.sqrt(sum(c * c for c in ahead))
            if nb == 0.0 or na == 0.0:
                continue
            if sum(p * q for p, q in zip(back, ahead)) / (nb * na) > math.cos(math.radians(corner_degrees)):
                continue
            k = min(range(len(nodes)), key=lambda m: idist(ys[i], nodes[m]["y"]))
            if idist(ys[i], nodes[k]["y"]) <= 1.5 * max(nb, na) and (i, k) not in at_point:
                cuts.append((float(i), k, xs[i]))
        cuts.sort(key=lambda c: c[0])
        # consecutive points at the same node (a located point next to its neighbour) are one cut
        merged = []
        for c in cuts:
            if merged and merged[-1][1] == c[1] and c[0] - merged[-1][0] <= 1.0:
                continue
            merged.append(c)
        # How each branch point was met: labelled by AUTO, or passed without a label (a run's start, at the
        # branch point it switches from, is neither).
        for position, k, _ in merged:
            i = int(position)
            if position == i and run["types"][i] == TY_BP:
                nodes[k]["labelled"] += 1
            elif nodes[k]["kind"] == "bp" and not (position == i and i == 0):
                nodes[k]["passed"] += 1
        # the pieces between consecutive cuts, and before the first and after the last
        bounds = [(0.0, None, xs[0])] + merged + [(float(len(xs) - 1), None, xs[-1])]
        for (p0, k0, x0), (p1, k1, x1) in zip(bounds, bounds[1:]):
            if p1 <= p0:
                continue
            inner = [i for i in range(len(xs)) if p0 < i < p1]
            piece_xs = [x0] + [xs[i] for i in inner] + [x1]
            if sum(dist(identity(a), identity(b)) for a, b in zip(piece_xs, piece_xs[1:])) < node_tolerance:
                continue
            # for every point of the piece, its index in the run (None where a cut falls between two points)
            indices = [int(p0) if p0 == int(p0) else None] + inner + [int(p1) if p1 == int(p1) else None]
            pieces.append(dict(run=run_id, xs=piece_xs, start_node=k0, end_node=k1, indices=indices))

    def polyline_length(xs):
        ys = [identity(x) for x in xs]
        return sum(dist(a, b) for a, b in zip(ys, ys[1:]))

    def midpoint(xs):
        ys = [identity(x) for x in xs]
        half = 0.5 * polyline_length(xs)
        walked = 0.0
        for a, b in zip(ys, ys[1:]):
            step = dist(a, b)
            if walked + step >= half and step > 0.0:
                t = (half - walked) / step
                return tuple(p + t * (q - p) for p, q in zip(a, b))
            walked += step
        return ys[-1]

    # Edges: complete pieces, once per node pair and course.
    edges = []
    for piece in pieces:
        if piece["start_node"] is None or piece["end_node"] is None:
            continue
        pair = frozenset((piece["start_node"], piece["end_node"]))
        mid = midpoint(piece["xs"])
        duplicate = None
        for e_id, edge in enumerate(edges):
            if edge["pair"] != pair:
                continue
            if on_polyline(edge["index"], mid, node_tolerance) is not None:
                duplicate = e_id
                break
        if duplicate is not None:
            piece["edge"] = duplicate
            edges[duplicate]["copies"] += 1
            continue
        index = SegmentIndex(0.25)
        ys = [identity(x) for x in piece["xs"]]
        for a, b in zip(ys, ys[1:]):
            index.add(a, b, len(edges))
        piece["edge"] = len(edges)
        edges.append(dict(pair=pair, piece=piece, index=index, copies=1, length=polyline_length(piece["xs"])))

    # Open pieces: on an edge, or a part of the graph traced only partly.
    all_edges = SegmentIndex(0.25)
    for e_id, edge in enumerate(edges):
        ys = [identity(x) for x in edge["piece"]["xs"]]
        for a, b in zip(ys, ys[1:]):
            all_edges.add(a, b, e_id)
    uncovered = []
    edge_of_point = {}  # (run, index of the point in the run) -> edge, -1 off every edge
    for piece in pieces:
        if "edge" in piece:
            for i in piece["indices"]:
                if i is not None:
                    edge_of_point[(piece["run"], i)] = piece["edge"]
            continue
        ys = [identity(x) for x in piece["xs"]]
        on = [on_polyline(all_edges, y, node_tolerance) for y in ys]
        for i, e in zip(piece["indices"], on):
            if i is not None:
                edge_of_point[(piece["run"], i)] = -1 if e is None else e
        off = [y for y, e in zip(ys, on) if e is None]
        piece["edge"] = -1
        if off:
            # once per course: an open piece whose midpoint lies on an open piece kept before is a copy
            mid = midpoint(piece["xs"])
            copy = next((u for u in uncovered if on_polyline(u["index"], mid, node_tolerance) is not None), None)
            if copy is not None:
                copy["copies"] += 1
                continue
            index = SegmentIndex(0.25)
            for a, b in zip(ys, ys[1:]):
                index.add(a, b, len(uncovered))
            uncovered.append(dict(run=piece["run"], points=len(ys), off_edges=len(off),
                                  length=polyline_length(piece["xs"]), index=index, copies=1))

    # Branches: pair the edge ends with opposite tangents at every node; the components are the curves.
    ends_at = {}
    for e_id, edge in enumerate(edges):
        xs = edge["piece"]["xs"]
        for side, k, x_end, x_next in ((0, edge["piece"]["start_node"], xs[0], xs[1]),
                                        (1, edge["piece"]["end_node"], xs[-1], xs[-2])):
            ends_at.setdefault(k, []).append((e_id, side, chart_direction(x_end, x_next, nodes[k]["x"])))
    parent = list(range(len(edges)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    node_degree = {}
    for k, ends in sorted(ends_at.items()):
        node_degree[k] = len(ends)
        scored = sorted((opposite_score(a[2], b[2]), ia, ib)
                        for ia, a in enumerate(ends) for ib, b in enumerate(ends) if ia < ib)
        used = set()
        for score, ia, ib in scored:
            if score > -pair_cosine:
                break
            if ia in used or ib in used:
                continue
            used.update((ia, ib))
            parent[find(ends[ia][0])] = find(ends[ib][0])
    curves = {}
    for e_id in range(len(edges)):
        curves.setdefault(find(e_id), []).append(e_id)
    curve_of_edge = {}
    for c_id, (_, members) in enumerate(sorted(curves.items(), key=lambda kv: min(kv[1]))):
        for e_id in members:
            curve_of_edge[e_id] = c_id

    return dict(nodes=nodes, pieces=pieces, edges=edges, uncovered=uncovered, curve_of_edge=curve_of_edge,
                edge_of_point=edge_of_point,
                curves=len(curves), node_degree=node_degree, runs=runs)


def evaluate(evaluator, points, path, sigma_min=False):
    """Largest |R|_inf of the points in Frontier's boundary system (residual.cpp); with sigma_min, also the
    largest smallest singular value of its Jacobian (how far branch points are from being singular)."""
    with open(path, "w") as f:
        for x in points:
            f.write(" ".join("%.17g" % c for c in x) + "\n")
    command = [evaluator] + (["--sigma-min"] if sigma_min else []) + [path]
    out = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", help="runs.json written by driver.py")
    parser.add_argument("--evaluator", required=True, help="the residual program built from residual.cpp")
    parser.add_argument("--csv", help="write every point of every run here")
    parser.add_argument("--nodes-csv", help="write the distinct nodes here")
    parser.add_argument("--node-tolerance", type=float, default=1e-4,
                        help="two points closer than this (identity, xi up to sign) are one node; AUTO locates "
                             "branch points to about 1e-8 as a rule, to 1e-5 at worst in the runs seen")
    parser.add_argument("--corner-degrees", type=float, default=30.0,
                        help="a run that turns by more than this within a step of a node has changed curve there")
    parser.add_argument("--pair-cosine", type=float, default=0.9,
                        help="edge ends at a node are one curve if the cosine of their angle is below minus this")
    args = parser.parse_args()

    with open(args.runs) as f:
        data = json.load(f)
    problem = data["settings"].get("problem", "rrr")
    set_problem(problem)
    result = analyze(data, args.node_tolerance, args.pair_cosine, args.corner_degrees)
    runs, nodes, edges = result["runs"], result["nodes"], result["edges"]

    workdir = os.path.dirname(os.path.abspath(args.runs))
    res_steps = evaluate(args.evaluator, [x for r in runs for x in r["points"]],
                         os.path.join(workdir, "points_full.txt"))
    # A branch switch starts from the branch point as AUTO read it back from its s-file, 11 digits: that
    # first point is AUTO's output too, but not a point AUTO computed in that run.
    res_own = evaluate(args.evaluator, [x for r in runs for i, x in enumerate(r["points"])
                                        if not (i == 0 and r["kind"] == "switch")],
                       os.path.join(workdir, "points_own.txt"))
    res_printed = evaluate(args.evaluator, [x for r in runs for x in r["printed"]],
                           os.path.join(workdir, "points_printed.txt"))
    res_computed = evaluate(args.evaluator, [x for r in runs for x in r["computed"]],
                            os.path.join(workdir, "points_computed.txt"))
    res_bps = evaluate(args.evaluator, [n["x"] for n in nodes if n["kind"] == "bp"],
                       os.path.join(workdir, "points_bp.txt"), sigma_min=True)

    names = ("u1,u2,v1,v2,v3,xi1,xi2" if problem == "rrr" else "x,y,z,v1,v2,v3,xi1,xi2,xi3")
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("branch,%s,point,type,edge,curve\n" % names)
            for r_id, run in enumerate(runs):
                for i, (x, ty) in enumerate(zip(run["points"], run["types"])):
                    edge = result["edge_of_point"].get((r_id, i), -1)
                    curve = result["curve_of_edge"].get(edge, -1)
                    f.write("%d,%s,%d,%s,%d,%d\n" % (r_id, ",".join("%.17g" % c for c in x), i,
                                                     TYPE_NAMES.get(ty, str(ty)), edge, curve))
    if args.nodes_csv:
        with open(args.nodes_csv, "w") as f:
            f.write("node,kind,%s,edge_ends,labelled,passed\n" % names)
            for k, n in enumerate(nodes):
                f.write("%d,%s,%s,%d,%d,%d\n" % (k, n["kind"], ",".join("%.17g" % c for c in n["x"]),
                                                 result["node_degree"].get(k, 0), n["labelled"], n["passed"]))

    steps = sum(len(r["points"]) for r in runs)
    summary = dict(
        auto_runs=data["auto_runs"],  # invocations of AUTO
        branches_run=len(data["runs"]),  # branches AUTO computed (one per run unless AUTO switches itself)
        runs_failed=sum(1 for r in data["runs"] if r["failed"]),
        branches_stopped_by_nmx=sum(1 for r in runs if len(r["points"]) >= data["settings"]["nmx"]),
        steps=steps,
        branch_points_distinct=sum(1 for n in nodes if n["kind"] == "bp"),
        branch_points_labelled=sum(1 for r in runs for t in r["types"] if t == TY_BP),
        branch_points_passed_unlabelled=sum(n["passed"] for n in nodes),
        edges_distinct=len(edges),
        edges_total_length=sum(e["length"] for e in edges),
        branches_distinct=result["curves"],
        pieces_off_every_edge=len(result["uncovered"]),
        max_residual_steps=res_steps["max_residual"],
        max_residual_steps_not_restarts=res_own["max_residual"],
        max_residual_printed=res_printed["max_residual"],
        max_residual_all_computed=res_computed["max_residual"],
        max_residual_branch_points=res_bps["max_residual"],
        max_sigma_min_branch_points=res_bps.get("max_sigma_min"),
        points_evaluated=res_steps["points"],
        points_full_precision=sum(r.get("matched", 0) for r in runs),
        wall_s=data["wall_s"],
        continuation_wall_s=data["continuation_wall_s"],
        cpu_s=data["cpu_s"],
        cpu_python_s=data["cpu_python_s"],  # AUTO's Python layer (and the driver's few lines)
        cpu_exe_s=data["cpu_exe_s"],  # the AUTO executables (and the exetime wrapper)
        exe_wall_s=data["exe_wall_s"],
        auto_reported_total_time_s=data["auto_reported_total_time_s"],
        branch_points_not_switched=data.get("branch_points_not_switched", 0),
        notes=data["notes"] + ["off-edge piece: run %(run)d, %(off_edges)d of %(points)d points, length %(length).3g, "
                               "traced %(copies)d times" % u for u in result["uncovered"]],
    )
    if problem == "orthoglide":
        # the slice equation, z - c = 0, is not in Frontier's boundary system: checked here
        level = data["settings"]["z"]
        summary["z"] = level
        summary["max_slice_residual"] = max((abs(x[2] - level) for r in runs for x in r["computed"]), default=0.0)
    json.dump(summary, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
