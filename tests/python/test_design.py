"""frontier.sweep() and frontier.optimize(): the design studies of the command line, on the 2R arm whose
area, pi sqrt(3) l1 l2, and optimum under a budget on l1 + l2 (l1 = l2) are known in closed form."""

import math

import numpy as np
import pytest

import frontier


def test_a_sweep_gives_every_design_its_area_and_gradient():
    s = frontier.sweep("rr", {"l1": (0.5, 1.5, 3), "l2": 0.6}, jobs=2)
    assert s.complete and s.measure == "area"
    assert np.allclose(s.columns["l1"], [0.5, 1.0, 1.5])
    assert np.allclose(s.values, math.pi * math.sqrt(3) * s.columns["l1"] * 0.6, rtol=1e-9)
    assert np.allclose(s.columns["d_area_d_l1"], math.pi * math.sqrt(3) * 0.6, rtol=1e-6)
    assert s.rows[1]["status"] == "ok" and s.rows[1]["l1"] == 1.0
    assert s.to_csv().splitlines()[0].startswith("l1,l2,area,")


def test_shards_partition_the_grid():
    full = frontier.sweep("rr", {"l1": [0.5, 0.7, 0.9, 1.1, 1.3]})
    parts = [frontier.sweep("rr", {"l1": [0.5, 0.7, 0.9, 1.1, 1.3]}, shard=(i, 2)) for i in (1, 2)]
    assert sorted(np.concatenate([p.columns["l1"] for p in parts])) == list(full.columns["l1"])
    with pytest.raises(ValueError, match="shard"):
        frontier.sweep("rr", {"l1": 1.0}, shard=(3, 2))


def test_the_optimum_under_a_budget_is_the_closed_form_one():
    best = frontier.optimize("rr", {"l1": (0.2, 1.6), "l2": (0.4, 1.8)}, sum="l1+l2=1.6")
    assert best.complete, best.reason
    assert best.parameters["l1"] == pytest.approx(0.8, abs=1e-6)
    assert best.parameters["l2"] == pytest.approx(0.8, abs=1e-6)
    assert best.value == pytest.approx(math.pi * math.sqrt(3) * 0.64, rel=1e-9)
    assert best.document["budget"] == "l1+l2=1.6" and best.history
    with pytest.raises(frontier.UsageError, match="not volume"):
        frontier.optimize("rr", {"l1": (0.2, 1.6)}, maximize="volume")


def test_a_spatial_mechanism_is_swept_by_its_volume():
    s = frontier.sweep("torus", {"b": (0.5, 0.75, 2)}, levels=3)
    assert s.complete and s.measure == "volume"
    a = frontier.describe("torus")["parameters"]["a"]
    exact = 2 * math.pi**2 * a * s.columns["b"] ** 2  # Pappus: the disc of radius b round the core circle
    assert np.allclose(s.values, exact, rtol=1e-6)
    assert s.columns["status"] == ["ok", "ok"] and isinstance(s.columns["message"], list)
