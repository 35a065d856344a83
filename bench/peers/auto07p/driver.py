#!/usr/bin/env python3
"""driver.py: traces the RRR boundary graph with AUTO-07p, through AUTO's own Python interface.

With --problem orthoglide --z c it traces the Orthoglide slice z = c (orthoglide.f90) the same way: the
start of STPNT, both directions, switching at every new branch point; the level goes to AUTO as PAR(10)
and, for STPNT, as the environment variable ORTHOGLIDE_Z.

It starts from the fully extended arm (the STPNT of rrr.f90), continues in both directions, and switches
branches (ISW=-1) at every branch point (BP) AUTO reports, in both directions, recursively, until no run
reports a branch point that was not seen before. Branch points are told apart by their physical identity
(u, sin v, xi up to sign): theta_j = pi/3 sin v_j makes v_j and pi - v_j the same configuration, and xi and
-xi the same boundary normal, so a branch point met again in a mirror image is not switched at twice.

AUTO's own branch switching for algebraic problems (MXBF > 0, all in one run) is off by default: it does
not tell a branch point met again from a new one, so on this graph it re-traces the same few branches
until MXBF runs out. --native-mxbf N measures it (one run per direction from the start, no recursion).

Every run is bounded by NMX steps and stopped by UZSTOP once a joint variable v_j leaves [-W, W],
W = pi/2 + margin: beyond pi/2 a branch only retraces its own mirror image (v_j -> pi - v_j), and the margin
lets AUTO see the sign change of its branch-point function at v_j = +-pi/2 before the stop.

Output (--output, JSON): per run its start, its points in order (the rows of AUTO's b-file, every
continuation step, replaced by the same points at full precision from the fort.71 dump of rrr.f90's PVLS
where they match), their AUTO types and labels; the branch points; the timings. analyze.py turns this into
the figures. AUTO's chatter on standard output goes to WORKDIR/auto.log.
"""
import argparse
import json
import math
import os
import sys
import time

AUTO_DIR = os.environ.get("AUTO_DIR", "/usr/lib/auto-07p")

# AUTO's numeric type of a branch point in the b-file (parseB.type_translation_dict)
TY_BP = 1

# The problems: AUTO's equation file, its state dimension NDIM, the number of unknowns (PAR(1) and the
# state), where the joint variables v and the multipliers xi are among the unknowns, and which monitor
# parameters UZSTOP watches (the v's).
PROBLEMS = {
    "rrr": dict(e="rrr", ndim=6, nx=7, v=(2, 3, 4), xi=(5, 6), uz=(3, 4, 5)),
    # a z-slice of the Orthoglide, z = c = PAR(10) (orthoglide.f90)
    "orthoglide": dict(e="orthoglide", ndim=8, nx=9, v=(3, 4, 5), xi=(6, 7, 8), uz=(4, 5, 6)),
}
PROBLEM = PROBLEMS["rrr"]


def identity(x):
    """The physical identity of a point X = (u, v, xi) (RRR: (u1, u2, v1, v2, v3, xi1, xi2)): the joint
    variables through sin v (RRR: theta = pi/3 sin v; Orthoglide: rho = 1 + sin v)."""
    return [math.sin(c) if k in PROBLEM["v"] else c for k, c in enumerate(x)]


def identity_distance(a, b):
    """Distance of two identities, xi up to its sign."""
    k0 = PROBLEM["xi"][0]
    d_plus = sum((p - q) ** 2 for p, q in zip(a, b))
    d_minus = sum((p - q) ** 2 for p, q in zip(a[:k0], b[:k0])) + sum((p + q) ** 2 for p, q in zip(a[k0:], b[k0:]))
    return math.sqrt(min(d_plus, d_minus))


def read_bfile(path):
    """The branches of an AUTO b-file (fort.7), each a list of rows (TY, LAB, [PAR(1)..PAR(nx)]), one row
    per continuation step (RRR: nx = 7).

    rrr.f90's PVLS keeps PAR(2..7) = (u2, v1, v2, v3, xi1, xi2), so PAR(1..7) is the whole point. The
    columns are BR PT TY LAB PAR(1) L2-NORM PAR(2) ... PAR(7); header lines have BR = 0 and separate the
    branches of one run (there are several only with AUTO's own branch switching, MXBF > 0)."""
    branches, in_header = [], True
    nx = PROBLEM["nx"]
    with open(path) as f:
        for line in f:
            fields = line.split()
            if len(fields) < nx + 5 or fields[0] == "0":
                in_header = True
                continue
            if in_header:
                branches.append([])
                in_header = False
            ty, lab = int(fields[2]), int(fields[3])
            values = [float(fields[4])] + [float(v) for v in fields[6:nx + 5]]
            branches[-1].append((ty, lab, values))
    return branches


def read_dump(path):
    """The points rrr.f90's PVLS wrote at full precision, consecutive repeats removed (AUTO calls PVLS
    more than once on the same point)."""
    points = []
    if not os.path.exists(path):
        return points
    with open(path) as f:
        for line in f:
            x = [float(v) for v in line.split()]
            if len(x) == PROBLEM["nx"] and (not points or x != points[-1]):
                points.append(x)
    return points


def same_printed(a, b):
    """a is b as AUTO prints it: 11 significant digits, so a relative difference below 5e-11."""
    return all(abs(p - q) <= 2e-10 * max(abs(p), abs(q)) + 1e-300 for p, q in zip(a, b))


def match_full_precision(rows, dump):
    """Replaces the 11-digit b-file points by the full-precision PVLS points they print, in order.

    The dump also holds points AUTO computed but did not keep as steps (the iterates that locate special
    points), so the match searches forward from the previous one. Returns (points, number matched)."""
    out, matched, cursor = [], 0, 0
    for _, _, printed in rows:
        found = None
        for k in range(cursor, len(dump)):
            if same_printed(printed, dump[k]):
                found = k
                break
        if found is None:  # not in order: look everywhere before giving up on full precision
            for k in range(len(dump)):
                if same_printed(printed, dump[k]):
                    found = k
                    break
        if found is None:
            out.append(printed)
        else:
            out.append(dump[found])
            cursor = found
            matched += 1
    return out, matched


def read_total_times(path):
    """AUTO's own 'Total Time' of every run, in seconds, from the log of its standard output (the
    executable prints it there whatever IID is; fort.9 has it only for IID > 0)."""
    times = []
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if line.strip().startswith("Total Time"):
                    try:
                        times.append(float(line.split()[-1]))
                    except ValueError:
                        pass
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--workdir", required=True, help="directory holding rrr.f90 or orthoglide.f90 (and its build)")
    parser.add_argument("--problem", choices=sorted(PROBLEMS), default="rrr",
                        help="rrr (the planar arm) or orthoglide (a z-slice, level --z)")
    parser.add_argument("--z", type=float, default=0.0, help="the level c of the Orthoglide slice z = c")
    parser.add_argument("--output", help="JSON file for the runs (not written with --build-only)")
    parser.add_argument("--build-only", action="store_true", help="compile rrr.exe through AUTO and stop")
    parser.add_argument("--exetime", help="exetime wrapper: log the wall time of every AUTO executable")
    parser.add_argument("--ds", type=float, default=0.01, help="first step (DS)")
    parser.add_argument("--dsmax", type=float, default=0.1, help="largest step (DSMAX)")
    parser.add_argument("--dsmin", type=float, default=1e-7, help="smallest step (DSMIN)")
    parser.add_argument("--eps", type=float, default=1e-10, help="EPSL = EPSU (Newton, relative)")
    parser.add_argument("--epss", type=float, default=1e-8, help="EPSS (location of special points)")
    parser.add_argument("--itnw", type=int, default=10, help="ITNW, Newton iterations per step")
    parser.add_argument("--itmx", type=int, default=9, help="ITMX, iterations to locate a special point")
    parser.add_argument("--nmx", type=int, default=400, help="NMX, steps per run")
    parser.add_argument("--iid", type=int, default=0,
                        help="IID, the amount of diagnostics in fort.9 (0: none; 2, AUTO's default, costs about 25%% more)")
    parser.add_argument("--margin", type=float, default=0.5, help="window W = pi/2 + margin on every v_j")
    parser.add_argument("--bp-tolerance", type=float, default=1e-4,
                        help="two branch points closer are one (AUTO locates them to 1e-8 as a rule, 1e-5 at worst)")
    parser.add_argument("--native-mxbf", type=int, default=0,
                        help="instead of the driver's recursion, AUTO's own branch switching with this MXBF, "
                             "one run per direction from the start")
    parser.add_argument("--max-runs", type=int, default=400, help="bound on the number of AUTO runs")
    args = parser.parse_args()
    global PROBLEM
    PROBLEM = PROBLEMS[args.problem]

    wall_start = time.perf_counter()
    cpu_start = os.times()
    os.chdir(args.workdir)
    # AUTO's Python layer and its executable both write progress to standard output; keep it in a log so
    # that the caller's standard output stays clean. The redirection is at the descriptor level because
    # the executable inherits descriptor 1.
    # gfortran's run-time library adds a note on standard error at the end of every executable (underflow
    # flags raised inside AUTO), so standard error goes to the log too while AUTO runs.
    log = os.open("auto.log", os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    real_stdout, real_stderr = os.dup(1), os.dup(2)
    os.dup2(log, 1)
    os.dup2(log, 2)
    os.close(log)

    def restore_output():
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(real_stdout, 1)
        os.dup2(real_stderr, 2)

    if args.exetime:
        os.environ["AUTO_COMMAND_PREFIX"] = os.path.abspath(args.exetime)
        os.environ["EXETIME_LOG"] = os.path.abspath("exetime.log")
        if os.path.exists("exetime.log"):
            os.remove("exetime.log")
    os.environ.setdefault("AUTO_DIR", AUTO_DIR)
    sys.path.insert(0, os.path.join(AUTO_DIR, "python"))
    # Debian 12's AUTO-07p reads its solutions with numpy when it can import it, and then calls numpy.bool,
    # which numpy 1.24 (Debian 12's) no longer has: with python3-numpy installed every run fails. Its own
    # array code, the one every figure here was measured with, is used instead.
    sys.modules["numpy"] = None
    import auto  # noqa: E402  (AUTO's CLUI: run(), solutions of bifurcation diagrams)

    window = math.pi / 2 + args.margin
    constants = dict(
        e=PROBLEM["e"], NDIM=PROBLEM["ndim"], IPS=0,  # an algebraic problem: no stability, no Hopf points
        # PAR(1) (RRR: u1, Orthoglide: x) is free; PAR(2..nx) are the monitors set in PVLS
        ICP=list(range(1, PROBLEM["nx"] + 1)),
        JAC=1, ISP=2, ILP=0,  # analytic Jacobian; detect branch points; folds in u1 mean nothing here
        MXBF=args.native_mxbf, NPR=0, IID=args.iid,
        NMX=args.nmx, DS=args.ds, DSMIN=args.dsmin, DSMAX=args.dsmax, IADS=1,
        EPSL=args.eps, EPSU=args.eps, EPSS=args.epss, ITNW=args.itnw, ITMX=args.itmx,
        UZSTOP={k: [-window, window] for k in PROBLEM["uz"]},
    )
    if args.problem == "orthoglide":
        # the level of the slice; AUTO sets the constant PAR only after STPNT, which reads it from the
        # environment to compute its start
        constants["PAR"] = {10: args.z}
        os.environ["ORTHOGLIDE_Z"] = repr(args.z)

    if args.build_only:
        try:
            auto.run(ISW=1, **dict(constants, NMX=2))
        finally:
            restore_output()
        return

    runs, branch_points, notes = [], [], []
    not_switched = []  # branch points left in the queue when --max-runs stopped the recursion
    queue = []  # (index into branch_points) waiting for a branch switch
    os.makedirs("runs", exist_ok=True)

    def one_run(kind, start, ds, source_bp=None):
        """One AUTO run; queues the branch points it reports for the first time.

        Only what the recursion needs is read here (the branch points of the s-file, at its 11 digits,
        enough to tell them apart); AUTO's files are moved aside and parsed after the timed part, so that
        the driver adds as little as possible to the time of AUTO's own Python layer."""
        if os.path.exists("fort.71"):
            os.remove("fort.71")
        run_id = len(runs)
        run = dict(kind=kind, source_bp=source_bp, ds=ds, failed=False)
        runs.append(run)
        kw = dict(constants, DS=ds)
        try:
            if start is None:
                diagram = auto.run(ISW=1, **kw)
            else:
                diagram = auto.run(start, ISW=-1, **kw)
            # The solutions are needed to restart from: take them before the next run overwrites fort.8.
            found = [s for s in diagram() if s["TY name"] == "BP"]
        except Exception as error:  # an AUTO failure ends this run only; the graph goes on
            notes.append("run %d (%s from %s, DS=%g) failed: %s" % (run_id, kind, source_bp, ds, error))
            run["failed"] = True
            return
        for name, kept in (("fort.7", "b"), ("fort.71", "p"), ("fort.9", "d")):
            if os.path.exists(name):
                os.replace(name, os.path.join("runs", "%s.%d" % (kept, run_id)))
        for solution in found:
            x = [solution["PAR(1)"]] + [solution.coordarray[i][0] for i in range(PROBLEM["ndim"])]
            ident = identity(x)
            known = next((k for k, bp in enumerate(branch_points)
                          if identity_distance(ident, bp["identity"]) < args.bp_tolerance), None)
            if known is not None:
                branch_points[known]["seen"] += 1
                continue
            branch_points.append(dict(point=x, identity=ident, run=run_id, label=solution["LAB"], seen=1,
                                      solution=solution))
            queue.append(len(branch_points) - 1)

    auto_start = time.perf_counter()
    try:
        one_run("seed", None, +args.ds)
        one_run("seed", None, -args.ds)
        while queue and not args.native_mxbf:
            if len(runs) + 2 > args.max_runs:
                notes.append("stopped at --max-runs %d with %d branch points not switched at"
                             % (args.max_runs, len(queue)))
                not_switched = list(queue)
                break
            bp = queue.pop(0)  # breadth first: the order, and so the result, depends on nothing but AUTO
            for sign in (+1, -1):
                one_run("switch", branch_points[bp]["solution"], sign * args.ds, source_bp=bp)
            branch_points[bp]["solution"] = None  # AUTO's Python layer garbage-collects before every run
    finally:
        restore_output()
    wall_end = time.perf_counter()
    cpu_end = os.times()

    # After the timed part: AUTO's files of every run, at full precision where the PVLS dump has the point.
    # A run of AUTO's own branch switching holds many branches: each becomes a record of its own.
    records = []
    for run_id, run in enumerate(runs):
        if run["failed"]:
            records.append(dict(run, points=[], printed=[], computed=[], types=[], labels=[], matched=0))
            continue
        dump = read_dump(os.path.join("runs", "p.%d" % run_id))
        for branch_no, rows in enumerate(read_bfile(os.path.join("runs", "b.%d" % run_id))):
            points, matched = match_full_precision(rows, dump)
            records.append(dict(run, auto_run=run_id, auto_branch=branch_no, points=points,
                                printed=[r[2] for r in rows], computed=dump if branch_no == 0 else [],
                                types=[r[0] for r in rows], labels=[r[1] for r in rows], matched=matched))
            if matched < len(rows):
                notes.append("run %d, branch %d: %d of %d points not found at full precision"
                             % (run_id, branch_no, len(rows) - matched, len(rows)))

    exe_times = []
    if args.exetime and os.path.exists("exetime.log"):
        with open("exetime.log") as f:
            exe_times = [float(line) for line in f if line.strip()]
    auto_times = read_total_times("auto.log")
    for bp in branch_points:
        bp.pop("solution", None)
    result = dict(
        settings=dict(vars(args), window=window),
        wall_s=wall_end - wall_start,  # the whole driver: Python start-up excluded, AUTO's import included
        continuation_wall_s=wall_end - auto_start,
        # processor time of the driver and of the AUTO executables it waited for: less sensitive than wall
        # time to the other jobs of a shared machine
        cpu_s=sum(getattr(cpu_end, f) - getattr(cpu_start, f)
                  for f in ("user", "system", "children_user", "children_system")),
        cpu_python_s=sum(getattr(cpu_end, f) - getattr(cpu_start, f) for f in ("user", "system")),
        cpu_exe_s=sum(getattr(cpu_end, f) - getattr(cpu_start, f) for f in ("children_user", "children_system")),
        exe_wall_s=sum(exe_times) if exe_times else None,
        exe_runs=len(exe_times),
        # AUTO's own clock, 3 digits per run: its computation without process start and file output
        auto_reported_total_time_s=sum(auto_times) if auto_times else None,
        auto_reported_runs=len(auto_times),
        auto_runs=len(runs),
        runs=records,
        branch_points=branch_points,
        branch_points_not_switched=len(not_switched),  # > 0: the --max-runs cap was hit
        notes=notes,
    )
    with open(args.output, "w") as f:
        json.dump(result, f)


if __name__ == "__main__":
    main()
