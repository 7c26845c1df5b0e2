"""The vestibular sense (issue 13, trial.vestibular) from Python: the sensor vector's 19 values (the
waist's roll, pitch and yaw last), controller_inputs_for / controller_inputs_layout, a 14- or 16-input
ControllerState stepping as nb_controller_step does inside a Trial with vestibular 1 (to the bit),
the 16-value form still accepted (the angles then 0), and any other length refused naming it."""
import numpy as np
import pytest

import neatbiped as nb
from test_clock import _step_beside_trial, grown_genome


def test_constants_and_layout():
    assert nb.NB_CONTROLLER_NUM_VESTIBULAR_INPUTS == 3
    assert [nb.controller_inputs_for(c, v) for c in (0, 1) for v in (0, 1)] == [11, 14, 13, 16]
    assert nb.controller_inputs_for(True, True) == nb.NB_CONTROLLER_MAX_INPUTS == 16
    for c in (False, True):
        for v in (False, True):
            layout = nb.controller_inputs_layout(nb.controller_inputs_for(c, v))
            assert layout == (c, v) and all(type(f) is bool for f in layout)
    with pytest.raises(nb.InvalidArgError, match="clock = 2, vestibular = 0"):
        nb.controller_inputs_for(2, 0)
    with pytest.raises(nb.InvalidArgError, match="vestibular = -1"):
        nb.controller_inputs_for(0, -1)
    for n in (0, 12, 15, 17):
        with pytest.raises(nb.InvalidArgError, match="not %d$" % n):
            nb.controller_inputs_layout(n)


def test_sensor_vector():
    assert nb.NUM_SENSORS == 19 and nb.NUM_SENSORS_NO_ANGLES == 16
    assert nb.SENSOR_NAMES[16:] == ("waist_roll", "waist_pitch", "waist_yaw")
    assert nb.SENSOR_NAMES[15] == "com_vel_y" and len(nb.SENSOR_NAMES) == 19
    b = nb.Biped(nb.Morphology.from_name("female-p50"))
    assert b.sensors.shape == (19,) and b.sensors[16:].tolist() == [0.0, 0.0, 0.0]   # standing
    b.set_targets([0.5, 0.9, 0.9, 0.5, 0.1, 0.1, 0.5])   # an unbalanced pose: it tips over
    for _ in range(300):
        b.step()
    s = b.sensors
    assert np.abs(s[16:18]).max() > 0.05, s                # leaning (roll or pitch)
    assert b.sensors_dict["waist_yaw"] == s[18]


class _NoAngles:
    """A ControllerState stepped with the 16-value form (the waist's angles left out: 0)."""
    def __init__(self, st):
        self.st = st

    def step(self, s):
        return self.st.step(s[:nb.NUM_SENSORS_NO_ANGLES])


@pytest.mark.parametrize("clock", [0, 1])
def test_vestibular_state_equals_trial(clock):
    """A 14-input (16 with the clock, and phase resetting) state steps as the trial's own
    nb_controller_step, to the bit, on the 19 sensor values; on the 16-value form (angles 0) other
    targets; the trial's waist angles are not 0."""
    g = grown_genome(nb.controller_inputs_for(clock, 1), seed=4)
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    tc.duration_s = 10.0
    tc.vestibular = 1
    tc.output_tau_s = 0.1
    if clock:
        tc.clock_hz = 0.9
        tc.clock_reset = 1
    t = nb.Trial(g, m, tc, 1.0)   # the harness holds it up for the 10 s; the waist still sways
    ctrl = nb.Controller(g)
    assert ctrl.num_inputs == (16 if clock else 14)

    def state():
        cs = ctrl.new_state(m.scales())
        cs.set_filter(tc.output_tau_s, tc.control_period_s)
        cs.set_clock(tc.clock_hz, tc.control_period_s)
        cs.set_clock_reset(tc.clock_reset)
        return cs
    cs = state()
    sensors, ours, differs = _step_beside_trial(t, cs, _NoAngles(state()))
    assert len(ours) >= 140                       # the whole 10 s
    assert max(np.abs(s[16:]).max() for s in sensors) > 1e-3   # the waist turns or leans
    assert differs > len(ours) // 4, "%d of %d ticks" % (differs, len(ours))   # and the angles drive the targets


def test_sixteen_values_still_work():
    """The 16-value form: angles 0, the same bits as 19 values with zero angles; a plain controller
    ignores the angles; 17 values are refused naming the count."""
    m = nb.Morphology.from_name("female-p50")
    g14 = grown_genome(14, seed=5)
    g11 = nb.Genome.minimal(nb.NeatConfig(11, 4), 3)
    rng = np.random.default_rng(1)
    a, b = nb.Controller(g14).new_state(m.scales()), nb.Controller(g14).new_state(m.scales())
    p, q = nb.Controller(g11).new_state(m.scales()), nb.Controller(g11).new_state(m.scales())
    for _ in range(50):
        s = rng.uniform(-1, 1, 19)
        s[13] = 0.9
        zero = s.copy()
        zero[16:] = 0
        assert a.step(s[:16]).tolist() == b.step(zero).tolist()
        assert p.step(s[:16]).tolist() == q.step(s).tolist()
    for st in (a, p):
        with pytest.raises(nb.InvalidArgError, match="17 values given, 19 needed \\(or 16 without"):
            st.step(np.zeros(17))
    with pytest.raises(nb.InvalidArgError, match="18 values given"):
        nb.controller_inputs(m.scales(), np.zeros(18), 0)
    assert nb.controller_inputs(m.scales(), np.full(19, 0.5), 1).shape == (11,)
