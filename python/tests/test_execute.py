# gur.execute: the same document as `gur execute --json` for the same
# options, from the same code; bad options raise. Builds with gur::sim only.
import pytest

import gur
from conftest import EXAMPLES, run_gur

pytestmark = pytest.mark.skipif(not hasattr(gur, "execute"), reason="built without gur::sim")


def test_execute_is_gur_execute_json(gur_binary):
    code, expected = run_gur(gur_binary, ["execute", "--runs", "2", "--seed", "7", "--jobs", "2",
                                          "--quiet", "--json"])
    assert code == 0
    got = gur.execute(runs=2, seed=7, jobs=2)
    assert got == expected
    assert len(got["runs"]) == 2
    assert {"success", "time_to_goal", "force_error_rms", "soundness_failures"} <= set(got["runs"][0]["with"])


def test_execute_one_mode_with_options_is_gur_execute_json(gur_binary):
    code, expected = run_gur(gur_binary, ["execute", "--runs", "1", "--seed", "3", "--estimation", "on",
                                          "--mu", "0.2", "--sensing", "0.003,2e-5", "--quiet", "--json"])
    assert code == 0
    got = gur.execute(None, runs=1, seed=3, estimation="on", mu=0.2, sensing=(0.003, 2e-5))
    assert got == expected
    assert "without" not in got["runs"][0]


def test_execute_refuses_bad_options():
    with pytest.raises(ValueError):
        gur.execute(runs=0)
    with pytest.raises(ValueError):
        gur.execute(estimation="sometimes")
    with pytest.raises(ValueError):
        gur.execute(mu=-1.0)
    with pytest.raises(gur.TaskError) as e:
        gur.execute(sensing=(-1.0, 0.0))
    assert e.value.path == "sensing.delta_p"
    with pytest.raises(gur.TaskError) as e:
        gur.execute(reading=(0.0, 3.0))
    assert e.value.path == "reading.delta_phi"
    # Another task needs its plan; a plan for the wrong task has issues.
    with pytest.raises(ValueError):
        gur.execute(EXAMPLES / "chamfered-hole.json")
    with pytest.raises(gur.TaskError) as e:
        gur.execute(EXAMPLES / "chamfered-hole.json", plan=EXAMPLES / "peg-in-hole.plan.json", runs=1)
    assert e.value.path
    with pytest.raises(gur.TaskError):
        gur.execute(plan={"format": "gur-plan/1"})
