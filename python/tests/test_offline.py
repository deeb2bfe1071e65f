# Identification, the float C-slice and the float partition: the arrays
# agree with the JSON, and the JSON and SVG are `gur slice --float` and
# `gur partition --float`'s.
import math

import numpy as np
import pytest

import gur
from conftest import EXAMPLES, run_gur

PHI = 0.05


def test_identification_keeps_the_actual_contact_and_excludes_far_ones():
    ident = gur.ContactIdentifier(None)
    assert ident.contacts == gur.default_task().contacts
    verdicts = ident.identify((-0.23, -5.0, 0.0))
    assert [v["contact"] for v in verdicts] == ident.contacts
    by_label = {v["contact"]: v for v in verdicts}
    assert by_label["B:A.v0-B0.e5"]["verdict"] != "excluded"
    excluded = [v for v in verdicts if v["verdict"] == "excluded"]
    assert excluded
    for v in excluded:
        assert v["test"] != "none"
        assert v["amount"] >= 0
        assert v["contact"] in v["explanation"]
    assert ident.identify(np.array([-0.23, -5.0, 0.0])) == verdicts


def test_identification_refuses_bad_input():
    with pytest.raises(gur.TaskError) as e:
        gur.ContactIdentifier(None, sensing=(0.0, -1.0))
    assert e.value.path == "sensing.delta_phi"
    ident = gur.ContactIdentifier(None, sensing=(1e-3, 1e-5))
    assert ident.sensing == (1e-3, 1e-5)
    with pytest.raises(ValueError):
        ident.identify((math.inf, 0.0, 0.0))
    with pytest.raises(TypeError):
        ident.identify((1.0, 2.0))


def test_the_slice_arrays_are_its_json():
    s = gur.slice(None, PHI)
    j = s.to_dict()
    assert s.phi == PHI
    assert s.uncertain == j["uncertain"]
    assert s.vertices.shape == (len(j["vertices"]), 2)
    for i, v in enumerate(j["vertices"]):
        assert list(s.vertices[i]) == v["point"]
        assert s.vertex_err[i] == v["err"]
        assert s.vertex_contacts[i] == v["contacts"]
    assert s.pieces.shape == (len(j["pieces"]), 2)
    for i, p in enumerate(j["pieces"]):
        assert list(s.pieces[i]) == [p["source"], p["target"]]
        assert [s.piece_contacts[i]] == p["contacts"]
        assert s.piece_uncertain[i] == p["uncertain"]
    assert s.candidates == [c["contact"] for c in j["candidates"]]
    assert s.candidate_segments.shape == (len(j["candidates"]), 2, 2)
    cells = s.cells
    assert len(cells["x_left"]) == len(j["free_cells"])
    for i, c in enumerate(j["free_cells"]):
        assert (c["x_left"] is None and cells["x_left"][i] == -math.inf) or cells["x_left"][i] == c["x_left"]
        assert (c["x_right"] is None and cells["x_right"][i] == math.inf) or cells["x_right"][i] == c["x_right"]
        assert cells["bottom"][i] == c["bottom"] and cells["top"][i] == c["top"]
        assert cells["component"][i] == c["component"]
        assert list(cells["sample"][i]) == c["sample"]
    assert s.free_adjacency.tolist() == [[a["a"], a["b"], a["wall"]] for a in j["free_adjacency"]]
    assert s.contact_adjacency.tolist() == [[a["a"], a["b"], a["vertex"]] for a in j["contact_adjacency"]]
    assert s.free_components == j["free_components"]
    assert s.contact_components == j["contact_components"]


def test_the_cedges_are_the_piece_vertices_of_two_or_more_contacts():
    s = gur.slice(None, PHI)
    on_pieces = set(s.pieces.flatten().tolist())
    expected = [i for i in range(len(s.vertices)) if i in on_pieces and len(s.vertex_contacts[i]) >= 2]
    assert s.cedges.tolist() == expected
    assert len(expected) > 0
    np.testing.assert_array_equal(s.cedge_points, s.vertices[expected])
    assert s.cedge_contacts == [s.vertex_contacts[i] for i in expected]
    assert f"{len(expected)} C-edges" in repr(s)


def test_the_slice_is_gur_slice_float(gur_binary, tmp_path):
    out = tmp_path / "s.svg"
    code, answer = run_gur(gur_binary, ["slice", "--float", "--phi", repr(PHI), "--json", "--svg", str(out)])
    assert code == 0
    s = gur.slice(gur.default_task(), PHI)
    assert s.to_dict() == answer["slice"]["float"]
    assert s.svg() == out.read_text()


def test_the_svg_takes_a_view_and_a_position():
    s = gur.slice(None, PHI)
    full = s.svg()
    assert full.lstrip().startswith("<") and "</svg>" in full
    assert s.svg(view=(-20, -20, 20, 20), at=(0.0, 5.0)) != full
    with pytest.raises(ValueError):
        s.svg(view=(1, 1, 0, 0))
    with pytest.raises(ValueError):
        s.svg(at=(math.nan, 0))


def test_a_bad_slice_is_refused():
    with pytest.raises(ValueError):
        gur.slice(None, math.nan)
    with pytest.raises(gur.TaskError):
        gur.slice({"format": "gur-task/1"}, 0.0)


def test_the_partition_is_gur_partition_float(gur_binary):
    code, answer = run_gur(gur_binary, ["partition", "--float", "--json"])
    assert code == 0
    p = gur.partition()
    expected = answer["partition"]["float"]
    # The time it took differs from run to run; everything else is the same.
    p["stats"].pop("seconds")
    expected["stats"].pop("seconds")
    assert p == expected
    assert p["items"]
    item = p["items"][0]
    assert {"face", "edge_from", "edge_to", "sample_phi", "uncertain"} <= set(item)


def test_another_task_s_partition(gur_binary):
    f = EXAMPLES / "chamfered-hole.json"
    code, answer = run_gur(gur_binary, ["partition", "--float", "--json", str(f)])
    assert code == 0
    p = gur.partition(f)
    p["stats"].pop("seconds")
    answer["partition"]["float"]["stats"].pop("seconds")
    assert p == answer["partition"]["float"]
