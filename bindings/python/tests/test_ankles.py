"""Ankles under the networks (issue 13, trial.ankle_outputs) from Python: a 6-output genome's
ControllerState steps as the trial's own controller (to the bit, its 7 targets and its 4 ankle
targets), Biped.set_ankle_targets moves the ankles and refuses bad input naming it, the Gait counts
the ankles' reversals, and a genome whose outputs do not match the setting is refused."""
import json

import numpy as np
import pytest

import neatbiped as nb
from test_clock import grown_genome


def grown6(num_inputs=16, seed=5):
    g = grown_genome(num_inputs, seed=seed, num_outputs=nb.controller_outputs_for(1))
    assert g.num_outputs == 6
    return g


def _ankle_trial_config():
    tc = nb.TrialConfig()
    tc.duration_s = 5.0
    tc.vestibular = 1
    tc.clock_hz = 0.9
    tc.clock_reset = 1
    tc.output_tau_s = 0.1
    tc.ankle_outputs = 1
    tc.fall_on_touch = 0
    tc.biped.ankle_parallel = 1
    return tc


def test_constants():
    assert nb.controller_outputs_for(0) == nb.NB_CONTROLLER_NUM_OUTPUTS == 4
    assert nb.controller_outputs_for(1) == nb.NB_CONTROLLER_MAX_OUTPUTS == 6
    assert nb.NUM_ANKLE_TARGETS == 4 and len(nb.ANKLE_TARGET_NAMES) == 4
    with pytest.raises(nb.InvalidArgError, match="ankles = 2"):
        nb.controller_outputs_for(2)
    assert nb.TrialConfig().ankle_outputs == 0


def test_state_equals_trial():
    g = grown6()
    m = nb.Morphology.from_name("male-p50")
    tc = _ankle_trial_config()
    t = nb.Trial(g, m, tc, 1.0)
    ctrl = nb.Controller(g)
    assert ctrl.num_outputs == 6 and ctrl.num_inputs == 16
    cs = ctrl.new_state(m.scales())
    cs.set_filter(tc.output_tau_s, tc.control_period_s)
    cs.set_clock(tc.clock_hz, tc.control_period_s)
    cs.set_clock_reset(tc.clock_reset)
    assert cs.ankle_targets().tolist() == [0.5] * 4
    assert t.ankle_targets.tolist() == [0.5] * 4
    gait = nb.Gait(200)
    ticks, moved = 0, 0
    while True:
        targets = cs.step(t.biped.sensors)
        done = t.tick()
        gait.add_trial(t)
        assert targets.tolist() == t.targets.tolist(), "tick %d" % ticks
        assert cs.ankle_targets().tolist() == t.ankle_targets.tolist(), "tick %d" % ticks
        moved += np.abs(t.ankle_targets - 0.5).max() > 0.02
        ticks += 1
        if done:
            break
    assert ticks >= 70 and moved > ticks // 2
    rv = json.loads(gait.metrics_json())["reversal_rate"]
    assert set(nb.ANKLE_TARGET_NAMES) <= set(rv)


def test_shape_must_match():
    g6 = grown6(11, seed=3)
    m = nb.Morphology.from_name("female-p50")
    with pytest.raises(nb.InvalidArgError, match="6 outputs and the trial's ankle_outputs is 0"):
        nb.Trial(g6, m, nb.TrialConfig())
    tc = nb.TrialConfig()
    tc.ankle_outputs = 1
    g4 = nb.Genome.minimal(nb.NeatConfig(11, 4), 1)
    with pytest.raises(nb.InvalidArgError, match="4 outputs and the trial's ankle_outputs is 1"):
        nb.Trial(g4, m, tc)
    assert nb.Controller(g4).num_outputs == 4
    assert nb.Controller(g4).new_state(m.scales()).ankle_targets().tolist() == [0.5] * 4
    tc.ankle_outputs = 2
    with pytest.raises(nb.InvalidArgError, match="ankle_outputs"):
        nb.Trial(g4, m, tc)


def test_biped_ankle_targets():
    m = nb.Morphology.from_name("male-p50")
    b = nb.Biped(m)
    b.set_harness(1.0)
    with pytest.raises(nb.InvalidArgError, match="ankle_l_sagittal.*not finite"):
        b.set_ankle_targets([0.5, 0.5, float("nan"), 0.5])
    with pytest.raises(nb.InvalidArgError):
        b.set_ankle_targets([0.5, 0.5, 0.5])
    b.set_ankle_targets([0.9, 0.5, 0.5, 0.1])
    b.step(150)
    a = b.joint_angles
    assert a[nb.NB_DOF_ANKLE_R_SAGITTAL] > 0.5 and a[nb.NB_DOF_ANKLE_L_CORONAL] < -0.15
    t = nb.Trial(nb.Genome.minimal(nb.NeatConfig(11, 4), 1), m)
    with pytest.raises(nb.StateError, match="read-only"):
        t.biped.set_ankle_targets([0.5] * 4)


def test_population_add_outputs():
    """A population's genomes get the ankles' outputs unconnected: each walks the same trial bits under
    ankle_outputs 1 as before without it."""
    cfg = nb.NeatConfig(11, 4)
    cfg.pop_size = 20
    pop = nb.Population(cfg, 3)
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    tc.duration_s = 2.0
    before = [nb.run_trial(g, m, tc, 0.5).distance_m for g in pop]
    with pytest.raises(nb.InvalidArgError, match="k = 0"):
        pop.add_outputs(0)
    pop.add_outputs(2)
    tc.ankle_outputs = 1
    assert all(g.num_outputs == 6 for g in pop)
    assert [nb.run_trial(g, m, tc, 0.5).distance_m for g in pop] == before
