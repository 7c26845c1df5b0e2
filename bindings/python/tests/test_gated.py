"""Gated inputs (issue 13, session 17; trial.gated_inputs) from Python: the counts (25 with the clock, 31 with
the vestibular sense too), a gated ControllerState stepping as the trial's nb_controller_step does to the bit
(and a second state as the first), and the setting refused without a clock. The inputs' values themselves are
tests/test_actuation.c's test_gated_inputs."""
import numpy as np
import pytest

import neatbiped as nb
from test_clock import _step_beside_trial, grown_genome


def test_counts():
    assert nb.controller_inputs_for_gated(1, 0, 1) == 25
    assert nb.controller_inputs_for_gated(1, 1, 1) == 31
    assert nb.controller_inputs_for_gated(1, 1, 0) == 16
    with pytest.raises(nb.InvalidArgError, match="31 inputs has gated inputs"):
        nb.controller_inputs_layout(31)
    with pytest.raises(nb.InvalidArgError, match="gated = 1"):
        nb.controller_inputs_for_gated(0, 1, 1)
    with pytest.raises(nb.InvalidArgError, match="not 27$"):
        nb.controller_inputs_layout(27)
    assert nb.controller_inputs_layout_gated(25) == (True, False, True)
    assert nb.controller_inputs_layout_gated(31) == (True, True, True)
    assert nb.controller_inputs_layout_gated(16) == (True, True, False)
    with pytest.raises(nb.InvalidArgError, match="not 27$"):
        nb.controller_inputs_layout_gated(27)


def test_gated_state_equals_trial():
    g = grown_genome(31, seed=4)
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    tc.duration_s = 10.0
    tc.vestibular = 1
    tc.output_tau_s = 0.1
    tc.clock_hz = 0.9
    tc.clock_reset = 1
    tc.gated_inputs = 1
    t = nb.Trial(g, m, tc, 1.0)
    ctrl = nb.Controller(g)
    assert ctrl.num_inputs == 31
    def state():
        cs = ctrl.new_state(m.scales())
        cs.set_filter(tc.output_tau_s, tc.control_period_s)
        cs.set_clock(tc.clock_hz, tc.control_period_s)
        cs.set_clock_reset(tc.clock_reset)
        return cs
    sensors, ours, differs = _step_beside_trial(t, state(), state())
    assert len(ours) >= 140 and differs == 0
    assert len({tuple(x) for x in ours}) > 100   # it moves
    tc.clock_hz = 0.0
    tc.clock_reset = 0
    with pytest.raises(nb.InvalidArgError, match="gated_inputs = 1"):
        tc.validate()
