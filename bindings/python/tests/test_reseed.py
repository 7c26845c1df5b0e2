"""Session 15's recorded settings from Python: trial.push_reseed with TrialConfig.for_generation (each
generation's own pushes: seed push_seed + g * push_trials, a copy, refused without pushes or for a negative
generation, naming the field), and biped.ankle_offset_range (default 1, refused outside (0, 1])."""
import os

import pytest

import neatbiped as nb


def test_for_generation():
    tc = nb.TrialConfig()
    assert tc.push_reseed == 0
    tc.push_dv_mps = 0.01
    tc.push_seed = 7
    tc.push_trials = 3
    assert tc.for_generation(5).push_seed == 7   # no reseeding: the run's own pushes
    tc.push_reseed = 1
    g5 = tc.for_generation(5)
    assert (g5.push_seed, g5.push_reseed, tc.push_seed) == (22, 1, 7)   # a copy
    assert g5.push_dv_mps == tc.push_dv_mps and g5.duration_s == tc.duration_s
    assert tc.for_generation(0).push_seed == 7
    tc.push_seed = 2147483646
    assert tc.for_generation(1).push_seed == 1   # mod 2^31
    with pytest.raises(nb.InvalidArgError, match="generation -1"):
        tc.for_generation(-1)
    tc.push_dv_mps = 0
    with pytest.raises(nb.InvalidArgError, match="push_reseed = 1 .* push_dv_mps = 0"):
        tc.for_generation(0)


def test_json_and_recorded_files(root):
    tc = nb.TrialConfig.from_json('{"trial": {"push_dv_mps": 0.01, "push_reseed": 1}}')
    assert tc.push_reseed == 1
    assert '"push_reseed":1' in tc.to_json()
    with pytest.raises(nb.SchemaError, match="push_reseed = 1"):
        nb.TrialConfig.from_json('{"trial": {"push_reseed": 1}}')
    old = nb.ChampionDocument.load(os.path.join(root, "data/runs/au-female-p50-s1/champion.json")).trial()
    assert old.push_reseed == 0 and old.biped.ankle_offset_range == 1.0


def test_ankle_offset_range():
    tc = nb.TrialConfig()
    assert tc.biped.ankle_offset_range == 1.0
    tc.biped.ankle_offset_range = 0.5
    tc.validate()
    for bad in (0.0, 1.5):
        tc.biped.ankle_offset_range = bad
        with pytest.raises(nb.InvalidArgError, match="ankle_offset_range"):
            tc.validate()


def test_for_judge():
    """Session 17: trial.judge_trials and judge_candidates; for_judge is a copy with push_trials judge_trials."""
    tc = nb.TrialConfig()
    assert tc.judge_trials == 0 and tc.judge_candidates == 1
    assert tc.for_judge().push_trials == tc.push_trials
    tc.output_noise = 0.01
    tc.push_trials = 3
    tc.judge_trials = 20
    tc.judge_candidates = 4
    j = tc.for_judge()
    assert (j.push_trials, j.judge_trials, j.judge_candidates) == (20, 20, 4)
    assert tc.push_trials == 3   # a copy
    tc.output_noise = 0.0
    with pytest.raises(nb.InvalidArgError, match="judge_trials = 20"):
        tc.for_judge()


def test_champion_judged_fitness(root):
    """Session 17: ChampionResult.fitness, the fitness a champion was judged by; NaN for a file without it."""
    import math
    doc = nb.ChampionDocument.load(os.path.join(root, "data/runs/nz-male-p50-s1/champion.json"))
    r = doc.result()
    assert math.isnan(r.fitness)
    assert r.fitness_in_generation > 0
