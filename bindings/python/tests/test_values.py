"""Value classes and champion files from Python: misspelt fields raise, names match the JSON,
non-finite network inputs raise, load_champion repeats the recorded trial, classes are documented."""
import glob
import json
import math
import os
import subprocess

import numpy as np
import pytest

import neatbiped as nb


@pytest.mark.parametrize("make, good, typo", [
    (lambda: nb.TrialConfig(), "duration_s", "duraton_s"),
    (lambda: nb.NeatConfig(), "pop_size", "popsize"),
    (lambda: nb.BipedConfig(), "pd_gain", "pd_gian"),
    (lambda: nb.TrialConfig().biped, "pd_gain", "pdgain"),
    (lambda: nb.MotifConfig(), "num_random", "num_randoms"),
])
def test_misspelt_field_raises(make, good, typo):
    obj = make()
    before = getattr(obj, good)
    with pytest.raises(AttributeError, match="has no field '%s' \\(did you mean '%s'\\?\\)" % (typo, good)):
        setattr(obj, typo, 5)
    assert getattr(obj, good) == before
    assert not hasattr(obj, typo)
    setattr(obj, good, 7)                     # a real field still takes a value
    assert getattr(obj, good) == 7


def test_misspelt_field_without_near_name():
    with pytest.raises(AttributeError, match="TrialConfig has no field 'zzz'$"):
        nb.TrialConfig().zzz = 1


def test_distance_of_names():
    tc = nb.TrialConfig()
    tc.distance_of = "hindmost_foot"
    assert tc.distance_of == nb.NB_DISTANCE_HINDMOST_FOOT
    assert tc.as_dict()["distance_of"] == "hindmost_foot"
    tc.distance_of = nb.NB_DISTANCE_FOOT_AND_COM
    d = tc.as_dict()
    assert d["distance_of"] == "hindmost_foot_and_com"
    assert d == json.loads(tc.to_json())      # the JSON's names and nesting
    assert d["biped"]["pd_gain"] == tc.biped.pd_gain
    with pytest.raises(nb.InvalidArgError, match="'waist'"):
        tc.distance_of = "waist"
    assert tc.distance_of == nb.NB_DISTANCE_FOOT_AND_COM


def test_conn_from_alias(biped_config):
    g = nb.Genome.minimal(biped_config, 1)
    d = g.to_dict()
    assert [(c.from_, c.to) for c in g.conns] == [(c["from"], c["to"]) for c in d["conns"]]


def test_network_step_refuses_non_finite(biped_config):
    g = nb.Genome.minimal(biped_config, 1)
    st = nb.Network(g).new_state()
    good = np.zeros(11)
    out = st.step(good)
    for bad in (math.nan, math.inf, -math.inf):
        x = good.copy()
        x[4] = bad
        with pytest.raises(nb.InvalidArgError, match="input 4 is .*must be finite"):
            st.step(x)
        with pytest.raises(nb.InvalidArgError, match="must be finite"):
            st.run(x, 3)
    assert np.array_equal(st.outputs, out)    # the refused steps changed nothing


def test_load_champion_repeats_the_recorded_trial(root, replay_bin):
    paths = sorted(glob.glob(os.path.join(root, "data", "champions", "**", "*.json"), recursive=True))
    assert paths
    for p in paths:
        c = nb.load_champion(p)
        assert c.morph is not None and c.morph.name == c.provenance["morph"]
        assert c.trial is not None
        r = nb.run_trial(c.genome, c.morph, c.trial, harness=0.0)
        assert r.distance_m == c.result["distance_m"], p
        # one call in C (nb_champion_run), as Java or Lua would make it: the same trial, the same bits
        once = nb.ChampionDocument.load(p).run()
        assert (once.distance_m, once.duration_s, once.ticks) == (r.distance_m, r.duration_s, r.ticks), p
        # the C program, from the same file, agrees
        out = json.loads(subprocess.run([replay_bin, p, "--json"], check=True, capture_output=True, text=True).stdout)
        assert abs(out["distance_m"] - r.distance_m) < 5e-5


def test_load_champion_plain_genome_and_bad_file(tmp_path, biped_config):
    p = tmp_path / "g.json"
    p.write_text(nb.Genome.minimal(biped_config, 3).to_json())
    c = nb.load_champion(str(p))
    assert c.morph is None and c.trial is None and c.provenance == {} and c.result == {}
    assert c.genome.num_conns == 13 * 4
    bad = tmp_path / "bad.json"
    bad.write_text('{"genome": ')
    with pytest.raises(nb.ParseError):
        nb.load_champion(str(bad))
    with pytest.raises(nb.IOFailedError):
        nb.load_champion(str(tmp_path / "missing.json"))
    with pytest.raises(nb.NotFoundError, match="no morphology"):
        nb.ChampionDocument.load(str(p)).run()     # a plain genome: no body to run it on


def test_trial_message():
    cfg = nb.TrialConfig()
    cfg.duration_s = 0.21
    c = nb.load_champion(os.path.join(os.path.dirname(__file__), "..", "..", "..", "data", "champions", "v6", "male-p50.json"))
    t = nb.Trial(c.genome, c.morph, cfg)
    assert t.message == ""            # while it runs
    t.run()
    assert t.result.termination_str == "time" and t.message == ""   # only an unstable ending says why
    b = cfg.biped                     # coarse, stiff physics: the joints fly apart
    b.dt, b.pd_gain, b.torque_scale, b.max_servo_speed, b.solver_iterations, b.joint_erp, b.limit_erp = (
        0.02, 1000, 100, 1000, 1, 1, 1)
    cfg.control_period_s, cfg.fall_on_touch, cfg.fall_fraction, cfg.duration_s = 0.06, 0, 0.001, 2
    t = nb.Trial(c.genome, c.morph, cfg)
    t.run()
    assert t.result.termination_str == "unstable" and "pulled apart" in t.message


def test_trial_from_recorded_refuses_incomplete_settings():
    with pytest.raises(nb.SchemaError, match="recorded settings lack field 'control_period_s'"):
        nb.TrialConfig.from_recorded('{"trial": {"duration_s": 3}}')


@pytest.mark.parametrize("cls", [nb.Genome, nb.Population, nb.Network, nb.NetworkState, nb.Biped, nb.Controller,
                                 nb.ControllerState, nb.Trial, nb.Digraph, nb.MotifResult])
def test_classes_are_documented(cls):
    assert cls.__doc__ and "Proxy of" not in cls.__doc__ and len(cls.__doc__.strip()) > 30


def test_signatures_have_parameter_names():
    import inspect
    assert list(inspect.signature(nb.Trial.__init__).parameters) == ["self", "genome", "morph", "cfg", "harness"]
    assert list(inspect.signature(nb.Population.set_fitness).parameters) == ["self", "i", "fitness"]
    assert list(inspect.signature(nb.run_trial).parameters)[:2] == ["genome", "morph"]
    assert nb.Population.set_fitness.__doc__.startswith("set_fitness(Population self, int i, double fitness)")
    assert "Reports the fitness" in nb.Population.set_fitness.__doc__      # the C comment is kept


def test_build_id_names_a_commit(root):
    """The build id is the git describe of the tree the library was built from: a commit here."""
    bid = nb.build_id()
    assert bid
    if bid == "unknown":
        pytest.skip("library built outside git")
    commit = bid.split("-")[0]
    r = subprocess.run(["git", "-C", root, "cat-file", "-e", commit + "^{commit}"], capture_output=True, text=True)
    assert r.returncode == 0, (bid, r.stderr)


def test_copies_are_independent_and_configs_pickle(biped_config):
    import copy
    import pickle
    t = nb.TrialConfig()
    t.duration_s = 3
    t.biped.pd_gain = 12
    for c in (copy.copy(t), copy.deepcopy(t), pickle.loads(pickle.dumps(t))):
        assert (c.duration_s, c.biped.pd_gain) == (3, 12)
        c.duration_s = 7
        c.biped.pd_gain = 5
        assert (t.duration_s, t.biped.pd_gain) == (3, 12)   # a copy shared the C struct before
    b = pickle.loads(pickle.dumps(t.biped))
    assert b.as_dict() == t.biped.as_dict()
    n = nb.NeatConfig(11, 4)
    n.pop_size = 77
    assert pickle.loads(pickle.dumps(n)).pop_size == 77      # pickling NeatConfig failed before
    for m in (nb.Morphology.from_name("male-p12.5"), nb.Morphology.from_measures(nb.MALE, 1.8, 80, 0.3)):
        m2 = pickle.loads(pickle.dumps(m))
        assert (m2.name, m2.sex, m2.height_m, m2.mass_kg, m2.breadth_m) == (m.name, m.sex, m.height_m, m.mass_kg,
                                                                             m.breadth_m)
    r = nb.run_trial(nb.Genome.minimal(biped_config, 1), nb.Morphology.from_name("female-p50"), t)
    assert copy.deepcopy(r).distance_m == r.distance_m
    s = nb.ControllerScales.for_morph(nb.Morphology.from_name("female-p50"))
    s2 = copy.copy(s)
    s2.speed = 99
    assert s.speed != 99
