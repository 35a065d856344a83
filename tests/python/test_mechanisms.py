"""frontier.mechanisms() and frontier.describe() read the registry; bad names and arguments raise the
command line's errors as Python exceptions."""

import pytest

import frontier


def test_every_bundled_mechanism_is_listed():
    names = frontier.mechanisms()
    for name in ["ball", "delta", "elbow", "fivebar", "orthoglide", "rpr3", "rr", "rrr", "stewart", "torus"]:
        assert name in names
    assert names == sorted(names)


def test_describe_gives_outputs_joints_and_parameters():
    rr = frontier.describe("rr")
    assert rr["outputs"] == ["x", "y"]
    assert [j["name"] for j in rr["joints"]] == ["q1", "q2"]
    assert rr["joints"][1]["limited"] and rr["joints"][1]["lower"] == pytest.approx(3.141592653589793 / 6)
    assert rr["parameters"] == {"l1": 1.0, "l2": 0.6}
    assert rr["unknowns"][:2] == ["x", "y"]
    assert rr["source"].endswith("rr.cpp")


def test_an_unknown_mechanism_raises_mechanism_error():
    with pytest.raises(frontier.MechanismError, match="nope"):
        frontier.describe("nope")
    with pytest.raises(frontier.MechanismError, match="nope"):
        frontier.boundary("nope")


def test_an_unknown_parameter_raises_mechanism_error_before_anything_runs():
    with pytest.raises(frontier.MechanismError, match="l9"):
        frontier.boundary("rr", params={"l9": 1.0})


def test_a_boundary_of_a_spatial_mechanism_is_a_usage_error_that_names_the_alternative(cli):
    with pytest.raises(frontier.UsageError) as raised:
        frontier.boundary("orthoglide")
    assert isinstance(raised.value, ValueError)
    assert "frontier slices orthoglide" in str(raised.value)
    # The message is the command line's.
    _, done = cli("boundary", "orthoglide")
    assert done.returncode == 2
    assert str(raised.value) in done.stderr


def test_slices_and_surfaces_of_a_planar_mechanism_are_usage_errors():
    with pytest.raises(frontier.UsageError, match="three outputs"):
        frontier.slices("rr", z=[0.0])
    with pytest.raises(frontier.UsageError, match="three outputs"):
        frontier.surface("rr", levels=5)
    with pytest.raises(ValueError, match="levels"):
        frontier.surface("ball", levels=2)
    with pytest.raises(ValueError, match="kind"):
        frontier.surface("ball", levels=5, kind="sideways")
