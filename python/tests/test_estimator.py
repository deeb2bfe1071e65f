# gur.ContactEstimator: its results equal `gur eval`'s for the same query,
# one observation per call and the (n, 3) batch alike; bad contacts and
# tolerances raise gur.TaskError at their path; the state is read-only.
import json
import math

import numpy as np
import pytest

import gur
from conftest import default_task_dict, run_gur

# An insertion of the default peg: x near the hole's centre, y going down,
# a small rotation; some observations are off the contact and get refused.
OBSERVATIONS = [
    [-0.23, -5.0, 0.0],
    [-0.21, -10.0, 0.001],
    [-0.2, -12.0, -0.0005],
    [3.0, -7.0, 0.0],
    [-0.22, -14.0, 0.0008],
    [-0.24, -3.0, 0.0002],
]
CONTACT = {"type": "B", "vertex": 0, "object": 0, "edge": 5}
LABEL = "B:A.v0-B0.e5"


def eval_answer(gur_binary, observations, contact=CONTACT, sensing=None):
    query = {"task": default_task_dict(), "estimate": {"contact": contact, "observations": observations}}
    if sensing is not None:
        query["estimate"]["sensing"] = {"delta_p": sensing[0], "delta_phi": sensing[1]}
    code, answer = run_gur(gur_binary, ["eval", "--indent", "-1"], stdin=json.dumps(query))
    assert code == 0, answer
    return answer


def same(a, b):
    """A value of the module against gur eval's (null where not finite)."""
    if b is None:
        return a is None or not math.isfinite(a)
    return a == b


def check_against_eval(result, answer, type_b=True):
    steps = answer["steps"]
    assert len(result["status"]) == len(steps)
    for i, s in enumerate(steps):
        assert gur.STATUS_NAMES[result["status"][i]] == s["status"]
        assert result["accepted"][i] == s["accepted"]
        assert list(result["beta_range"][i]) == s["beta_range"]
        assert list(result["beta_range_err"][i]) == s["bounds"]["beta_range"]
        assert result["beta_e"][i] == s["beta_e"]
        assert result["beta_e_err"][i] == s["bounds"]["beta_e"]
        if s["vertex_estimate"] is None:
            assert np.isnan(result["vertex_estimate"][i]).all()
            assert np.isnan(result["d_f"][i])
            continue
        assert list(result["vertex_estimate"][i]) == s["vertex_estimate"]
        assert result["vertex_estimate_err"][i] == s["bounds"]["vertex_estimate"]
        assert same(result["vertex_radius"][i], s["vertex_radius"])
        assert same(result["vertex_radius_err"][i], s["bounds"]["vertex_radius"])
        if type_b:
            assert list(result["vertex_estimate_T"][i]) == s["vertex_estimate_T"]
            assert result["vertex_estimate_T_err"][i] == s["bounds"]["vertex_estimate_T"]
        else:
            assert np.isnan(result["vertex_estimate_T"][i]).all()
        assert result["edge_psi"][i] == s["edge"]["psi"]
        assert result["edge_d"][i] == s["edge"]["d"]
        assert result["edge_psi_err"][i] == s["bounds"]["edge"]["psi"]
        assert result["edge_d_err"][i] == s["bounds"]["edge"]["d"]
        assert result["d_f"][i] == s["d_f"]
        assert result["d_f_err"][i] == s["bounds"]["d_f"]


def test_the_batch_equals_gur_eval(gur_binary):
    answer = eval_answer(gur_binary, OBSERVATIONS)
    est = gur.ContactEstimator(gur.default_task(), LABEL)
    result = est.observe(np.array(OBSERVATIONS))
    assert set(gur.STATUS_NAMES[k] for k in result["status"]) >= {"ok"}
    assert "inconsistent_vertex" in [gur.STATUS_NAMES[k] for k in result["status"]]
    check_against_eval(result, answer)
    assert est.beta_max == answer["beta_max"]
    assert est.beta_max_err == answer["beta_max_err"]
    assert est.contact == answer["contact"]


def test_the_batch_equals_gur_eval_under_a_sensing_tolerance(gur_binary):
    sensing = (2e-3, 1e-5)
    answer = eval_answer(gur_binary, OBSERVATIONS, sensing=sensing)
    est = gur.ContactEstimator(None, CONTACT, sensing=sensing)
    assert est.sensing == sensing
    check_against_eval(est.observe(OBSERVATIONS), answer)


def test_a_type_a_contact_equals_gur_eval(gur_binary):
    # A's bottom edge e0 on B's corner v3 = (5.2, 0).
    label = "A:A.e0-B0.v3"
    assert label in gur.default_task().contacts
    obs = [[1.0, 0.0, 0.0], [0.5, 0.0, 0.0001], [0.8, 0.01, -0.0002]]
    answer = eval_answer(gur_binary, obs, contact={"type": "A", "edge": 0, "object": 0, "vertex": 3})
    est = gur.ContactEstimator(None, label)
    assert est.type == "A"
    result = est.observe(obs)
    assert "ok" in [gur.STATUS_NAMES[k] for k in result["status"]]
    check_against_eval(result, answer, type_b=False)


def test_one_call_per_step_equals_the_batch():
    batch = gur.ContactEstimator(None, LABEL).observe(np.array(OBSERVATIONS))
    est = gur.ContactEstimator(None, LABEL)
    for i, c in enumerate(OBSERVATIONS):
        forms = [tuple(c), list(c), np.array(c)]
        status = est.observe(forms[i % 3])
        assert status == gur.STATUS_NAMES[batch["status"][i]]
        assert est.observations == batch["accepted"][i]
        assert est.beta_range == tuple(batch["beta_range"][i])
        assert est.beta_range_err == tuple(batch["beta_range_err"][i])
        assert est.beta_e == batch["beta_e"][i]
        assert est.beta_e_err == batch["beta_e_err"][i]
        assert est.vertex_estimate == tuple(batch["vertex_estimate"][i])
        assert est.vertex_estimate_err == batch["vertex_estimate_err"][i]
        assert est.vertex_radius == batch["vertex_radius"][i]
        assert est.vertex_estimate_T == tuple(batch["vertex_estimate_T"][i])
        assert est.edge_psi == batch["edge_psi"][i]
        assert est.edge_d == batch["edge_d"][i]
        assert est.d_f == batch["d_f"][i]
        assert est.d_f_err == batch["d_f_err"][i]


def test_the_state_before_any_observation_is_the_nominal_one():
    est = gur.ContactEstimator(None, LABEL)
    assert est.observations == 0
    assert not est.has_estimate
    assert est.last_observation is None
    assert est.vertex_estimate is None
    assert est.beta_e == 0.0
    assert est.beta_range == (-est.beta_max, est.beta_max) or est.beta_range[1] >= est.beta_max
    assert est.type == "B"
    assert "B:A.v0-B0.e5" in repr(est)


def test_reset_returns_to_the_state_after_construction():
    est = gur.ContactEstimator(None, LABEL)
    fresh = (est.beta_range, est.beta_e, est.observations)
    assert est.observe((-0.23, -5.0, 0.0)) == "ok"
    assert est.has_estimate
    assert est.last_observation == (-0.23, -5.0, 0.0)
    assert len(est.beta_set) >= 1
    est.reset()
    assert (est.beta_range, est.beta_e, est.observations) == fresh


def test_a_refused_observation_leaves_the_state_unchanged():
    est = gur.ContactEstimator(None, LABEL)
    est.observe((-0.23, -5.0, 0.0))
    before = (est.beta_range, est.beta_e, est.vertex_estimate, est.d_f)
    assert est.observe((math.nan, 0.0, 0.0)) == "invalid_input"
    assert est.observe((30.0, 7.0, 0.0)) == "inconsistent_vertex"
    assert (est.beta_range, est.beta_e, est.vertex_estimate, est.d_f) == before


def test_the_state_is_read_only():
    est = gur.ContactEstimator(None, LABEL)
    for name in ("beta_e", "beta_range", "observations", "vertex_estimate", "d_f", "contact"):
        with pytest.raises(AttributeError):
            setattr(est, name, 0)


def test_bad_contacts_raise_task_error_at_contact():
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, "B:A.v0-B0")
    assert e.value.path == "contact" and e.value.code == "invalid_label"
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, "B:A.v9-B0.e5")
    assert e.value.path == "contact"
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, {"type": "B", "vertex": 0, "object": 0, "edge": 99})
    assert e.value.path.startswith("contact")
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, {"type": "C", "vertex": 0, "object": 0, "edge": 5})
    assert e.value.path.startswith("contact")
    with pytest.raises(TypeError):
        gur.ContactEstimator(None, 5)


def test_the_contact_path_is_gur_eval_s(gur_binary):
    contact = {"type": "B", "vertex": 0, "object": 0, "edge": 99}
    query = {"task": default_task_dict(), "estimate": {"contact": contact, "observations": []}}
    code, answer = run_gur(gur_binary, ["eval"], stdin=json.dumps(query))
    assert code == 2
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, contact)
    assert "estimate." + e.value.path == answer["error"]["path"]
    assert e.value.message == answer["error"]["message"]


def test_bad_sensing_raises_task_error_at_its_key():
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, LABEL, sensing=(-1.0, 0.0))
    assert e.value.path == "sensing.delta_p"
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, LABEL, sensing=(0.0, 2.0))
    assert e.value.path == "sensing.delta_phi"
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(None, LABEL, sensing={"delta_p": 0.001})
    assert e.value.path.startswith("sensing")
    with pytest.raises(TypeError):
        gur.ContactEstimator(None, LABEL, sensing=(1.0,))
    with pytest.raises(TypeError):
        gur.ContactEstimator(None, LABEL, sensing="small")


def test_a_bad_task_raises_task_error():
    d = default_task_dict()
    d["static"][0]["vertices"][2] = [30, "x"]
    with pytest.raises(gur.TaskError) as e:
        gur.ContactEstimator(d, LABEL)
    assert e.value.path.startswith("static[0].vertices[2]")


def test_bad_configurations_are_refused():
    est = gur.ContactEstimator(None, LABEL)
    with pytest.raises(ValueError):
        est.observe(np.zeros((4, 2)))
    with pytest.raises(ValueError):
        est.observe(np.zeros(4))
    with pytest.raises(TypeError):
        est.observe(("a", 0.0, 0.0))
    with pytest.raises(TypeError):
        est.observe(object())
    assert est.observations == 0
    empty = est.observe(np.zeros((0, 3)))
    assert empty["status"].shape == (0,)
    ints = est.observe(np.array([[0, -5, 0]]))
    assert ints["status"].dtype == np.uint8


def test_the_batch_arrays_have_their_shapes():
    r = gur.ContactEstimator(None, LABEL).observe(np.array(OBSERVATIONS))
    n = len(OBSERVATIONS)
    for key, shape in {
        "status": (n,), "accepted": (n,), "beta_range": (n, 2), "beta_range_err": (n, 2),
        "beta_e": (n,), "vertex_estimate": (n, 2), "vertex_estimate_T": (n, 2), "d_f": (n,),
        "edge_psi": (n,), "edge_d": (n,), "vertex_radius": (n,),
    }.items():
        assert r[key].shape == shape, key
        assert r[key].flags.writeable
