"""What the Python tests share: the frontier program beside the module (FRONTIER_CLI, set by CTest), to
compare the module's documents with the command line's, and matplotlib without a display."""

import json
import os
import subprocess

import matplotlib
import pytest

matplotlib.use("Agg")


def without_timings(value):
    """A document with its `seconds*` fields left out: everything else of a run is deterministic."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if not k.startswith("seconds")}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


@pytest.fixture
def cli(tmp_path):
    """Runs `frontier ARGS --out DIR -q` and returns DIR and the process."""
    program = os.environ.get("FRONTIER_CLI")
    if not program:
        pytest.skip("FRONTIER_CLI names no frontier program (CTest sets it)")

    def run(*args):
        out = tmp_path / "cli"
        done = subprocess.run([program, *args, "--out", str(out), "-q"], capture_output=True, text=True)
        return out, done

    return run


def load(path):
    with open(path) as f:
        return json.load(f)
