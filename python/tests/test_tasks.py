# Tasks from a dict, a JSON string, a file and os.PathLike; validate and
# describe as `gur validate --json` and `gur describe --json` write them; bad
# tasks raise gur.TaskError with the JSON path `gur validate` names.
import json
import math
import pathlib

import numpy as np
import pytest

import gur
from conftest import EXAMPLES, default_task_dict, run_gur


def test_every_source_gives_the_same_task(task_dict):
    path = EXAMPLES / "peg-in-hole.json"
    tasks = [
        gur.Task(task_dict),
        gur.Task(json.dumps(task_dict)),
        gur.Task(str(path)),
        gur.Task(path),
        gur.Task.from_dict(task_dict),
        gur.Task.from_json(json.dumps(task_dict)),
        gur.Task.from_file(path),
        gur.default_task(),
    ]
    for t in tasks:
        assert t == tasks[0]
    assert tasks[0].source == "<dict>"
    assert tasks[1].source == "<json>"
    assert tasks[2].source == str(path)
    assert gur.default_task().source == "<built-in peg-in-hole>"


def test_task_properties_are_the_file_s(task_dict):
    t = gur.Task(task_dict)
    assert t.name == "peg-in-hole"
    assert t.units == "mm"
    np.testing.assert_array_equal(t.moving, np.array(task_dict["moving"]["vertices"], dtype=float))
    assert len(t.statics) == 1
    np.testing.assert_array_equal(t.statics[0], np.array(task_dict["static"][0]["vertices"], float))
    assert "B:A.v0-B0.e5" in t.contacts
    assert t.warnings == []
    assert "peg-in-hole" in repr(t)


def test_to_dict_and_to_json_read_back_to_the_same_task():
    t = gur.default_task()
    assert gur.Task(t.to_dict()) == t
    assert gur.Task(t.to_json()) == t
    assert gur.Task(t.to_json(indent=-1)) == t
    assert gur.Task(t) == t


def test_task_properties_are_read_only():
    t = gur.default_task()
    with pytest.raises(AttributeError):
        t.name = "other"


def bad_task(task_dict):
    task_dict["moving"]["vertices"][1][0] = "five"
    task_dict["static"][0]["eps"] = -1
    return task_dict


def test_a_bad_task_raises_task_error_with_the_path_gur_validate_names(task_dict, gur_binary, tmp_path):
    bad = bad_task(task_dict)
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(bad))
    code, report = run_gur(gur_binary, ["validate", "--json", str(f)])
    assert code == 2
    errors = [d for d in report["diagnostics"] if d["severity"] == "error"]
    assert len(errors) >= 2
    for source in (bad, json.dumps(bad), str(f), f):
        with pytest.raises(gur.TaskError) as e:
            gur.Task(source)
        assert isinstance(e.value, ValueError)
        assert e.value.path == errors[0]["path"]
        assert e.value.message == errors[0]["message"]
        assert e.value.code == errors[0]["code"]
        assert [p for p, _, _ in e.value.errors] == [d["path"] for d in errors]
        assert str(e.value) == errors[0]["path"] + ": " + errors[0]["message"]


def test_a_missing_file_is_a_task_error_at_the_document(tmp_path):
    with pytest.raises(gur.TaskError) as e:
        gur.Task(tmp_path / "missing.json")
    assert e.value.path == ""
    assert "missing.json" in e.value.message


def test_a_json_syntax_error_is_a_task_error():
    with pytest.raises(gur.TaskError) as e:
        gur.Task('{"format": "gur-task/1", ')
    assert e.value.code


def test_a_value_json_cannot_hold_is_a_task_error(task_dict):
    task_dict["moving"]["eps"] = math.nan
    with pytest.raises(gur.TaskError) as e:
        gur.Task(task_dict)
    assert e.value.path == ""
    assert e.value.code == "not_json"


def test_a_wrong_type_is_a_type_error():
    for bad in (3, [1, 2], b"{}", None):
        with pytest.raises(TypeError):
            gur.Task(bad)


def test_validate_is_gur_validate_json(task_dict, gur_binary, tmp_path):
    good = tmp_path / "good.json"
    good.write_text(json.dumps(task_dict))
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(bad_task(default_task_dict())))
    for f in (good, bad):
        for strict in (False, True):
            args = ["validate", "--json"] + (["--strict"] if strict else []) + [str(f)]
            _, expected = run_gur(gur_binary, args)
            assert gur.validate(str(f), strict=strict) == expected
    assert gur.validate(task_dict)["valid"] is True
    assert gur.validate(task_dict)["file"] == "<dict>"
    assert gur.validate(bad_task(default_task_dict()))["valid"] is False


def test_validate_strict_refuses_warnings(task_dict):
    # An edge no longer than 2 eps has an unbounded orientation: a warning.
    task_dict["moving"]["vertices"] = [[-5, 0], [5, 0], [5, 40], [5, 40.05], [-5, 40]]
    loose = gur.validate(task_dict)
    assert loose["valid"] is True
    assert any(d["severity"] == "warning" for d in loose["diagnostics"])
    assert gur.validate(task_dict, strict=True)["valid"] is False
    assert gur.Task(task_dict).warnings == [d for d in loose["diagnostics"]]


def test_describe_is_gur_describe_json(gur_binary):
    _, expected = run_gur(gur_binary, ["describe", "--json"])
    assert gur.describe() == expected
    f = EXAMPLES / "chamfered-hole.json"
    _, expected = run_gur(gur_binary, ["describe", "--json", str(f)])
    assert gur.describe(str(f)) == expected


def test_describe_of_a_bad_task_raises(task_dict):
    with pytest.raises(gur.TaskError):
        gur.describe(bad_task(task_dict))


def test_version_is_the_project_s():
    text = (pathlib.Path(__file__).parents[2] / "CMakeLists.txt").read_text()
    assert f"VERSION {gur.__version__}" in text
