"""A short study with Frontier's Python module: the RRR arm's boundary (the paper's Fig. 2), how its area
grows with the first link, and a slice of the Orthoglide's workspace, each drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/design_study.py [OUTPUT_FOLDER]

writes rrr_boundary.png, rrr_sweep.png and orthoglide_slice.png into OUTPUT_FOLDER (default out/python).
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt  # noqa: E402

import frontier  # noqa: E402


def main(folder):
    os.makedirs(folder, exist_ok=True)

    # The boundary of the paper's RRR arm: every branch, bifurcation point and barrier, and the area.
    rrr = frontier.boundary("rrr", sensitivities=True)
    print(f"RRR: {len(rrr.branches)} branches, area {rrr.area:.9f}")
    for name, d in rrr.sensitivities.items():
        print(f"  d area / d {name} = {d:.6f}")
    ax = rrr.plot()
    ax.figure.savefig(os.path.join(folder, "rrr_boundary.png"), dpi=150)
    plt.close(ax.figure)

    # A design sweep: the area against the first link's length, on every core.
    sweep = frontier.sweep("rrr", {"l1": (3.0, 5.0, 9)})
    for l1, area in zip(sweep.columns["l1"], sweep.values):
        print(f"  l1 = {l1:.2f}: area {area:.6f}")
    ax = sweep.plot()
    ax.figure.savefig(os.path.join(folder, "rrr_sweep.png"), dpi=150)
    plt.close(ax.figure)

    # A slice of a spatial workspace: the Orthoglide at z = 0.5.
    (slice_,) = frontier.slices("orthoglide", z=[0.5])
    print(f"Orthoglide at z = 0.5: area {slice_.area:.9f}, complete: {slice_.complete}")
    ax = slice_.plot()
    ax.figure.savefig(os.path.join(folder, "orthoglide_slice.png"), dpi=150)
    plt.close(ax.figure)
    print(f"figures written to {folder}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "python"))
