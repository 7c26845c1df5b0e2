"""A C status becomes an exception of the matching class carrying the C message; bad input
loses nothing."""
import math

import numpy as np
import pytest

import neatbiped as nb
from neatbiped import _errors


@pytest.mark.parametrize("status", range(1, 12))
def test_every_status_maps_to_its_class(status):
    cls = _errors._BY_STATUS[status]
    with pytest.raises(cls) as ei:
        nb.raise_status(status, "message %d" % status)
    assert str(ei.value) == "message %d" % status and ei.value.message == "message %d" % status
    assert ei.value.status == status and isinstance(ei.value, nb.NeatBipedError)
    assert nb.status_str(status).startswith(cls.status_name)
    # an empty message falls back on the status name
    with pytest.raises(cls, match="^" + cls.status_name):
        nb.raise_status(status, "")


def test_builtin_bases():
    assert issubclass(nb.InvalidArgError, ValueError) and issubclass(nb.ParseError, ValueError)
    assert issubclass(nb.IOFailedError, OSError) and issubclass(nb.NotFoundError, LookupError)


def test_parse_error_message():
    with pytest.raises(nb.ParseError, match="malformed JSON at line 1 column 3") as ei:
        nb.Genome.from_json('{bad')
    assert ei.value.status == nb.NB_ERR_PARSE


def test_schema_error_names_the_field(biped_config):
    import json
    doc = json.loads(nb.Genome.minimal(biped_config, 1).to_json())
    doc["version"] = 99
    with pytest.raises(nb.VersionError, match="99"):
        nb.Genome.from_json(json.dumps(doc))
    doc["version"] = 1
    del doc["nodes"]
    with pytest.raises(nb.SchemaError, match="nodes"):
        nb.Genome.from_json(json.dumps(doc))


def test_io_error_names_the_file(tmp_path):
    missing = str(tmp_path / "nowhere" / "g.json")
    with pytest.raises(nb.IOFailedError, match="nowhere/g.json"):
        nb.Genome.load(missing)
    with pytest.raises(nb.IOFailedError, match="nowhere"):
        nb.Population.load(missing)


def test_unknown_morphology():
    with pytest.raises(nb.NotFoundError, match="'nobody'"):
        nb.Morphology.from_name("nobody")
    with pytest.raises(nb.InvalidArgError):
        nb.Morphology.from_measures(nb.FEMALE, float("nan"), 60.0, 0.27)


def test_config_errors_leave_config_unchanged():
    c = nb.NeatConfig(2, 1)
    before = c.to_json()
    with pytest.raises(nb.NeatBipedError, match="no_such_field"):
        c.update_json('{"no_such_field": 1}')
    with pytest.raises(nb.NeatBipedError, match="pop_size"):
        c.update_json('{"pop_size": -5}')
    assert c.to_json() == before
    c.pop_size = -5
    with pytest.raises(nb.InvalidArgError, match="pop_size"):
        c.validate()
    with pytest.raises(nb.InvalidArgError, match="pop_size"):
        nb.Population(c, 1)


def test_population_errors(biped_config):
    cfg = biped_config.copy()
    cfg.pop_size = 6
    pop = nb.Population(cfg, 2)
    with pytest.raises(nb.StateError, match="first advance"):
        pop.stats()
    assert pop.best() is None
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(nb.InvalidArgError, match="individual 0"):
            pop.set_fitness(0, bad)
    with pytest.raises(nb.InvalidArgError, match="individual 6"):
        pop.set_fitness(6, 1.0)
    with pytest.raises(nb.InvalidArgError, match="index 6"):
        pop.genome(6)
    pop.set_fitness(0, 1.0)
    with pytest.raises(nb.NeatBipedError) as ei:
        pop.advance()  # fitness of 1..5 missing
    assert ei.value.message
    assert pop.generation == 0  # nothing was lost: report the rest and advance
    for i in range(1, 6):
        pop.set_fitness(i, 1.0)
    pop.advance()
    assert pop.generation == 1


def test_network_and_biped_errors(biped_config):
    g = nb.Genome.minimal(biped_config, 1)
    st = nb.Network(g).new_state()
    with pytest.raises(nb.InvalidArgError, match="11 needed"):
        st.step([0.0] * 3)
    with pytest.raises(nb.InvalidArgError, match="Genome is required"):
        nb.Network(None)
    with pytest.raises(nb.InvalidArgError, match=r"11 inputs \(13 with the clock, 14 with the vestibular sense, 16 with both\) and 4 outputs \(6 with the ankles\), this one has 2 and 1"):
        nb.Controller(nb.Genome.minimal(nb.NeatConfig(2, 1), 1))
    m = nb.Morphology.from_name("female-p50")
    b = nb.Biped(m)
    with pytest.raises(nb.InvalidArgError, match="7 needed"):
        b.set_targets([0.5] * 6)
    with pytest.raises(nb.InvalidArgError, match="NaN"):
        b.set_targets([0.5, 0.5, math.nan, 0.5, 0.5, 0.5, 0.5])
    with pytest.raises(nb.InvalidArgError, match="outside"):
        b.set_harness(1.5)
    with pytest.raises(nb.InvalidArgError, match="segment 99"):
        b.segment_pose(99)
    assert b.time == 0.0  # the refused calls changed nothing
    t = nb.Trial(g, m)
    view = t.biped
    with pytest.raises(nb.StateError, match="read-only"):
        view.set_targets(np.full(7, 0.5))
    with pytest.raises(nb.StateError, match="read-only"):
        view.step()
    cs = nb.Controller(g).new_state(m.scales())
    with pytest.raises(nb.InvalidArgError, match="15 values given, 19 needed \\(or 16 without"):
        cs.step(np.zeros(15))
    with pytest.raises(nb.InvalidArgError, match="non-finite"):
        cs.step(np.full(16, np.nan))
    with pytest.raises(nb.InvalidArgError, match="harness"):
        nb.Trial(g, m, harness=2.0)
