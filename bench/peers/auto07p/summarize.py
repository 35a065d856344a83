#!/usr/bin/env python3
"""summarize.py: one JSON summary of several repetitions of the AUTO-07p peer (the outputs of analyze.py).

Times are noisy on a shared machine, so each is reported as the median over the repetitions, with every
value beside it. The counts and residuals come from AUTO, which is deterministic: they must be the same in
every repetition, and the summary says whether they were.
"""
import argparse
import json
import statistics
import sys

TIMES = ("wall_s", "continuation_wall_s", "exe_wall_s", "auto_reported_total_time_s", "cpu_s", "cpu_python_s",
         "cpu_exe_s")
COUNTS = ("auto_runs", "branches_run", "runs_failed", "branches_stopped_by_nmx", "steps", "branch_points_distinct",
          "branch_points_labelled", "branch_points_passed_unlabelled", "edges_distinct", "branches_distinct",
          "pieces_off_every_edge", "max_residual_steps", "max_residual_steps_not_restarts", "max_residual_printed", "max_residual_all_computed",
          "max_residual_branch_points", "max_sigma_min_branch_points", "points_evaluated", "points_full_precision", "edges_total_length",
          "branch_points_not_switched")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("summaries", nargs="+", help="analyze.py outputs, one per repetition")
    parser.add_argument("--settings", help="runs.json of one repetition, for the AUTO constants used")
    parser.add_argument("--auto-version", default="")
    parser.add_argument("--csv", default="")
    parser.add_argument("--nodes-csv", default="")
    parser.add_argument("--system", default="planar RRR arm, boundary system of the paper's eq. (6), start (7, 0, 0, 0, 0, 1, 0)")
    args = parser.parse_args()

    reps = []
    for path in args.summaries:
        with open(path) as f:
            reps.append(json.load(f))
    last = reps[-1]
    out = dict(peer="AUTO-07p (Debian auto-07p %s), driven by its Python interface" % args.auto_version,
               system=args.system,
               repetitions=len(reps))
    for key in TIMES:
        values = [r[key] for r in reps if r.get(key) is not None]
        out[key + "_median"] = statistics.median(values) if values else None
        out[key + "_all"] = values
    for key in COUNTS:
        out[key] = last.get(key)
    for key in ("z", "max_slice_residual"):
        if key in last:
            out[key] = last[key]
    out["identical_across_repetitions"] = all(all(r.get(key) == last.get(key) for key in COUNTS) for r in reps)
    if args.settings:
        with open(args.settings) as f:
            settings = json.load(f)["settings"]
        out["settings"] = {k: v for k, v in settings.items() if k not in ("workdir", "output", "exetime", "build_only")}
    out["points_csv"] = args.csv
    out["nodes_csv"] = args.nodes_csv
    out["notes"] = last["notes"]
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
