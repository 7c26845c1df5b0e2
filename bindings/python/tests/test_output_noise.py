"""Session 16's recorded settings from Python: trial.output_noise (motor noise on every target a trial sends,
seeded by push_seed): default 0, refused outside [0, 0.2] naming the field, written to JSON and read back,
0 for files written before it; a trial under it repeats to the bit, differs from one without it and from
another seed's; with push_trials and no pushes the fitness is the mean of the seeds' trials; push_reseed
may reseed the noise alone."""
import os

import pytest

import neatbiped as nb


def test_field():
    tc = nb.TrialConfig()
    assert tc.output_noise == 0.0
    tc.output_noise = 0.02
    tc.validate()
    assert '"output_noise":0.02' in tc.to_json()
    assert nb.TrialConfig.from_json('{"trial": {"output_noise": 0.05}}').output_noise == 0.05
    for bad in (-0.01, 0.3):
        tc.output_noise = bad
        with pytest.raises(nb.InvalidArgError, match="output_noise"):
            tc.validate()
    with pytest.raises(nb.SchemaError, match="output_noise"):
        nb.TrialConfig.from_json('{"trial": {"output_noise": 1}}')
    tc.output_noise = 0.01
    tc.push_reseed = 1
    tc.push_trials = 2
    assert tc.for_generation(3).push_seed == 1 + 3 * 2   # the noise alone is reseeded


def test_trials(root):
    doc = nb.ChampionDocument.load(os.path.join(root, "data/runs/rs-male-p50-s1/champion.json"))
    tc, g = doc.trial(), doc.genome()
    assert tc.output_noise == 0.0   # recorded before the field
    m = nb.Morphology.from_name("male-p50")
    tc.push_dv_mps, tc.push_trials, tc.push_reseed = 0.0, 1, 0
    quiet = nb.run_trial(g, m, tc, 0.0)
    tc.output_noise = 0.02
    a, b = nb.run_trial(g, m, tc, 0.0), nb.run_trial(g, m, tc, 0.0)
    assert (a.distance_m, a.duration_s, a.ticks) == (b.distance_m, b.duration_s, b.ticks)
    assert a.distance_m != quiet.distance_m
    fits = []
    for s in (1, 2, 3):
        tc.push_seed = s
        fits.append(nb.run_trial(g, m, tc, 0.0).fitness)
    assert len(set(fits)) == 3
    tc.push_seed, tc.push_trials = 1, 3
    three = nb.run_trial(g, m, tc, 0.0)
    assert three.fitness == (fits[0] + fits[1] + fits[2]) / 3
    assert three.distance_m == a.distance_m   # the result is the first trial's


def test_sensor_noise(root):
    tc = nb.TrialConfig()
    assert tc.sensor_noise == 0.0
    tc.sensor_noise = 0.3
    with pytest.raises(nb.InvalidArgError, match="sensor_noise"):
        tc.validate()
    assert nb.TrialConfig.from_json('{"trial": {"sensor_noise": 0.02}}').sensor_noise == 0.02
    doc = nb.ChampionDocument.load(os.path.join(root, "data/champions/v6/male-p50.json"))
    tc, g, m = doc.trial(), doc.genome(), nb.Morphology.from_name("male-p50")
    assert tc.sensor_noise == 0.0   # recorded before the field
    tc.duration_s = 4.0
    quiet = nb.run_trial(g, m, tc, 0.0)
    tc.sensor_noise = 0.05
    a, b = nb.run_trial(g, m, tc, 0.0), nb.run_trial(g, m, tc, 0.0)
    assert a.distance_m == b.distance_m and a.distance_m != quiet.distance_m
