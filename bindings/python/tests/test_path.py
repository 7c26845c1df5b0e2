"""The trial's centre-of-mass path (nb_trial_result.path_m, issue 13's novelty search) from Python:
one point a second while the trial ran, the same points as the C library's, and the novelty settings
read and checked as the other trial fields are."""
import json
import math

import pytest

import neatbiped as nb

CHAMP = "data/runs/r1-female-p50-s1/champion.json"


def test_path_of_a_fall_and_of_a_full_trial():
    c = nb.load_champion(CHAMP)
    r = nb.run_trial(c.genome, c.morph, c.trial)
    assert r.termination_str == "fell" and 5.0 < r.duration_s < 8.0
    path = r.path
    assert len(path) == r.path_samples == math.floor(r.duration_s)
    assert path[-1][0] > 0.5 * r.distance_m                  # the centre of mass came along
    assert all(b[0] > a[0] - 0.3 for a, b in zip(path, path[1:]))
    assert math.isnan(r.path_x(r.path_samples)) and math.isnan(r.path_y(-1))
    assert r.as_dict()["path_samples"] == r.path_samples
    tc = c.trial
    tc.unassisted_duration_s = 3.0
    r3 = nb.run_trial(c.genome, c.morph, tc)
    assert r3.termination_str == "time" and len(r3.path) == 3
    assert r3.path == path[:3]                              # the same trial, cut short: the same points


def test_novelty_fields():
    tc = nb.TrialConfig()
    assert (tc.novelty_weight, tc.novelty_k, tc.novelty_archive_add, tc.novelty_archive_max) == (0.0, 15, 4, 2500)
    tc.novelty_weight = 0.5
    assert json.loads(tc.to_json())["novelty_weight"] == 0.5
    c = nb.load_champion(CHAMP)
    tc = c.trial
    tc.novelty_weight = 1.5
    with pytest.raises(nb.InvalidArgError, match="novelty_weight = 1.5"):
        nb.run_trial(c.genome, c.morph, tc)
