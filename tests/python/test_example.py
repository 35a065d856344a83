"""The README's Python example runs as written and draws its three figures."""

import os
import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "design_study.py"


def test_the_example_study_writes_its_figures(tmp_path):
    done = subprocess.run([sys.executable, str(EXAMPLE), str(tmp_path)], capture_output=True, text=True,
                          env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert "area 31.4975" in done.stdout  # the RRR of the paper
    for name in ["rrr_boundary.png", "rrr_sweep.png", "orthoglide_slice.png"]:
        assert (tmp_path / name).stat().st_size > 1000, name
