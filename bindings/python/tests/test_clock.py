"""The controller's clock (issue 13) from Python: a 13-input genome's ControllerState, given the
clock with set_clock, steps as nb_controller_step does inside a Trial whose TrialConfig has
clock_hz (the same sensors, the same targets to the bit), reset() restarts the clock, and
set_clock refuses an 11-input controller with a message naming its input count; with
set_clock_reset(1) (trial.clock_reset) foot strikes restart the clock, again as the trial steps it."""
import os

import numpy as np
import pytest

import neatbiped as nb

HZ = 0.9


def grown_genome(num_inputs, seed=7, num_outputs=nb.NB_CONTROLLER_NUM_OUTPUTS):
    """A controller genome of num_inputs inputs (and num_outputs outputs: 6 with the ankles) with hidden
    neurons and recurrent links (a few generations under an arbitrary deterministic fitness, no physics),
    connected from every input past the 11 sensor ones (the clock's, the vestibular sense's: test_vestibular
    and test_ankles use it too)."""
    cfg = nb.NeatConfig(num_inputs, num_outputs)
    cfg.pop_size = 40
    cfg.add_node_prob = 0.5
    cfg.add_conn_prob = 0.5
    cfg.self_loop_fraction = 0.3
    pop = nb.Population(cfg, seed)
    for _ in range(6):
        for i, g in enumerate(pop):
            pop.set_fitness(i, float(g.num_nodes + 0.01 * (i % 7)))
        pop.advance()
    g = max((g.clone() for g in pop), key=lambda g: g.num_conns)
    froms = [c.from_ for c in g.conns]
    for k in range(nb.NB_CONTROLLER_NUM_INPUTS, num_inputs):
        assert 2 + k in froms, "no link from input %d" % k   # e.g. both clock inputs (nodes 13, 14)
    assert any(c.to <= c.from_ for c in g.conns)  # and recurrent
    assert g.num_inputs == num_inputs and g.num_nodes > 2 + num_inputs + num_outputs
    return g


@pytest.fixture(scope="module")
def clocked_genome():
    """A 13-input genome (grown_genome), connected from both clock inputs."""
    return grown_genome(nb.NB_CONTROLLER_NUM_INPUTS + nb.NB_CONTROLLER_NUM_CLOCK_INPUTS)


def test_constants():
    assert nb.NB_CONTROLLER_NUM_INPUTS + nb.NB_CONTROLLER_NUM_CLOCK_INPUTS == 13
    assert nb.NB_CONTROLLER_MAX_INPUTS == 13 + nb.NB_CONTROLLER_NUM_VESTIBULAR_INPUTS == 16


def test_clocked_state_equals_trial(clocked_genome):
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    tc.duration_s = 20.0
    tc.clock_hz = HZ
    tc.output_tau_s = 0.1
    t = nb.Trial(clocked_genome, m, tc, 1.0)   # the harness holds it up: the whole 20 s
    ctrl = nb.Controller(clocked_genome)
    assert ctrl.num_inputs == 13
    cs = ctrl.new_state(m.scales())
    cs.set_filter(tc.output_tau_s, tc.control_period_s)
    cs.set_clock(tc.clock_hz, tc.control_period_s)
    held = ctrl.new_state(m.scales())           # the same, its phase held at 0
    held.set_filter(tc.output_tau_s, tc.control_period_s)
    held.set_clock(0.0, tc.control_period_s)
    sensors, ours, differs = _step_beside_trial(t, cs, held)
    assert len(ours) >= 280                      # 20 s at 0.07 s: 18 clock periods
    assert differs > len(ours) // 2              # the clock drives the targets
    # reset() restarts the clock (and the rest): the same sequence again, and a fresh state agrees
    cs.reset()
    fresh = ctrl.new_state(m.scales())
    fresh.set_filter(tc.output_tau_s, tc.control_period_s)
    fresh.set_clock(HZ, tc.control_period_s)
    for s, want in zip(sensors, ours):
        assert cs.step(s).tolist() == want.tolist()
        assert fresh.step(s).tolist() == want.tolist()


def test_set_clock_refused(clocked_genome):
    m = nb.Morphology.from_name("female-p50")
    g11 = nb.Genome.minimal(nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS), 1)
    ctrl = nb.Controller(g11)
    assert ctrl.num_inputs == 11
    cs = ctrl.new_state(m.scales())
    with pytest.raises(nb.InvalidArgError, match="11 inputs"):
        cs.set_clock(HZ)
    cs.set_clock(0.0)                            # no clock: allowed on any controller
    c13 = nb.Controller(clocked_genome).new_state(m.scales())
    with pytest.raises(nb.InvalidArgError, match="out of range"):
        c13.set_clock(11.0)
    with pytest.raises(nb.InvalidArgError, match="period_s"):
        c13.set_clock(HZ, 0.0)
    with pytest.raises(nb.InvalidArgError, match="clock_hz"):
        nb.Trial(g11, m, _trial(HZ))             # the trial: the same rule
    with pytest.raises(nb.InvalidArgError, match="13 inputs"):
        nb.Trial(clocked_genome, m, _trial(0.0))


def _step_beside_trial(t, cs, other):
    """Steps state cs on the sensors of trial t, tick by tick to its end, asserting its targets are the
    trial's own to the bit; other steps on the same sensors. (sensors, cs's targets, the number of ticks
    where other's targets differ)."""
    sensors, ours, differs = [], [], 0
    while True:
        s = t.biped.sensors
        targets = cs.step(s)
        differs += other.step(s).tolist() != targets.tolist()
        done = t.tick()
        assert targets.tolist() == t.targets.tolist(), "tick %d" % len(ours)
        sensors.append(s)
        ours.append(targets)
        if done:
            return sensors, ours, differs


def _trial(hz):
    tc = nb.TrialConfig()
    tc.clock_hz = hz
    return tc


def _strikes(sensors):
    """Foot strikes as nb_controller_step detects them (contact from > 0 to < 0 since the last
    step, from both feet down at the reset): (right, left)."""
    prev, r, l = (-1.0, -1.0), 0, 0
    for s in sensors:
        if s[7] < 0 and prev[0] > 0:
            r += 1
        elif s[8] < 0 and prev[1] > 0:
            l += 1
        prev = (s[7], s[8])
    return r, l


def test_clock_reset_state_equals_trial(root):
    """Phase resetting (trial.clock_reset): a clocked 13-input state given set_clock_reset(1) steps
    as the trial's own nb_controller_step over a harnessed trial whose feet strike the ground (an
    evolved clock champion's, data/runs/hf-female-p50-s1, held up by the full harness for 20 s), to
    the bit; a free clock on the same sensors gives other targets; reset() restarts it."""
    c = nb.load_champion(os.path.join(root, "data", "runs", "hf-female-p50-s1", "champion.json"))
    g, m, tc = c.genome, c.morph, c.trial
    assert g.num_inputs == 13 and tc.clock_hz > 0 and tc.clock_reset == 0
    tc.clock_reset = 1
    tc.duration_s = 20.0
    tc.unassisted_duration_s = 0.0
    t = nb.Trial(g, m, tc, 1.0)
    ctrl = nb.Controller(g)
    cs = ctrl.new_state(m.scales())
    cs.set_filter(tc.output_tau_s, tc.control_period_s)
    cs.set_clock(tc.clock_hz, tc.control_period_s)
    cs.set_clock_reset(tc.clock_reset)
    free = ctrl.new_state(m.scales())            # the same clock, running free
    free.set_filter(tc.output_tau_s, tc.control_period_s)
    free.set_clock(tc.clock_hz, tc.control_period_s)
    sensors, ours, differs = _step_beside_trial(t, cs, free)
    r, l = _strikes(sensors)
    assert len(ours) >= 280                      # the whole 20 s
    assert r >= 10 and l >= 10, "strikes: right %d, left %d" % (r, l)   # the reset is exercised
    assert differs > len(ours) // 2              # and changes the targets
    cs.reset()                                   # both feet down, tick 0, offset 0
    for s, want in zip(sensors, ours):
        assert cs.step(s).tolist() == want.tolist()


def test_set_clock_reset_refused(clocked_genome):
    m = nb.Morphology.from_name("female-p50")
    g11 = nb.Genome.minimal(nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS), 1)
    cs = nb.Controller(g11).new_state(m.scales())
    with pytest.raises(nb.InvalidArgError, match="11 inputs"):
        cs.set_clock_reset(1)
    cs.set_clock_reset(0)                        # a free clock: allowed on any controller
    c13 = nb.Controller(clocked_genome).new_state(m.scales())
    with pytest.raises(nb.InvalidArgError, match="on = 2"):
        c13.set_clock_reset(2)
    c13.set_clock_reset(1)
    tc = _trial(0.0)
    tc.clock_reset = 1
    with pytest.raises(nb.InvalidArgError, match="clock_reset"):
        nb.Trial(clocked_genome, m, tc)          # the trial: a reset needs a clock
