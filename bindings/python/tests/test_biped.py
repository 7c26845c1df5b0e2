"""The biped from Python: a trial gives the same result as build/bin/replay on the same genome, a
Trial equals the same loop written with Biped + ControllerState, and the vectors are numpy; the
body spec follows the morphology tables."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import neatbiped as nb


@pytest.fixture(scope="module")
def walker(biped_config):
    """A genome that moves: the best of a short evolution on the real fitness (harness on)."""
    cfg = biped_config.copy()
    cfg.pop_size = 16
    tc = nb.TrialConfig()
    tc.duration_s = 2.0
    m = nb.Morphology.from_name("female-p50")
    pop = nb.Population(cfg, 11)
    for _ in range(2):
        pop.evaluate(lambda g: nb.run_trial(g, m, tc, 0.5).fitness, workers=2)
        pop.advance()
    return pop.best()[0]


def replay(bin_, path, morph, harness=0.0, seconds=None):
    cmd = [bin_, path, "--morph", morph, "--json", "--harness", repr(harness)]
    if seconds:
        cmd += ["--seconds", repr(seconds)]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


@pytest.mark.parametrize("morph,harness,seconds", [("female-p50", 0.0, None), ("male-p95", 0.0, None),
                                                   ("female-p50", 0.7, 3.0), ("female-p50", 0.7, None)])
def test_trial_matches_replay(tmp_path, replay_bin, walker, morph, harness, seconds):
    path = str(tmp_path / "walker.json")
    walker.save(path)
    c = replay(replay_bin, path, morph, harness, seconds)
    tc = nb.TrialConfig()
    if seconds:
        tc.duration_s = seconds
    r = nb.run_trial(nb.Genome.load(path), nb.Morphology.from_name(morph), tc, harness)
    assert round(r.distance_m, 4) == pytest.approx(c["distance_m"], abs=1e-12)
    assert round(r.duration_s, 3) == pytest.approx(c["duration_s"], abs=1e-12)
    assert round(r.fitness, 6) == pytest.approx(c["fitness"], abs=1e-12)
    assert (r.ticks, r.termination_str) == (c["ticks"], c["termination"])
    # tick by tick gives the same as run_trial
    t = nb.Trial(walker, nb.Morphology.from_name(morph), tc, harness)
    ticks = 0
    while not t.tick():
        ticks += 1
    q = t.result
    assert (q.distance_m, q.fitness, q.ticks, q.termination) == (r.distance_m, r.fitness, r.ticks, r.termination)


def test_trial_equals_python_loop(walker):
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    t = nb.Trial(walker, m, tc)
    view = t.biped
    b = nb.Biped(m, tc.biped)
    cs = nb.Controller(walker).new_state(m.scales())
    steps = int(round(tc.control_period_s / b.dt))
    assert steps == 10   # physics v2: 10 steps of 7 ms per 0.07 s tick
    compared = 0
    for _ in range(10):
        s = b.sensors
        assert isinstance(s, np.ndarray) and s.shape == (19,) and s.dtype == np.float64
        assert s.tolist() == view.sensors.tolist()
        targets = cs.step(s)
        done = t.tick()
        assert targets.tolist() == t.targets.tolist()
        if done:
            break  # a trial that ends by a fall stops inside the control period; the loop below would not
        b.set_targets(targets)
        assert b.step(steps) == steps
        assert b.state_hash() == view.state_hash()
        assert b.joint_angles.tolist() == view.joint_angles.tolist()
        compared += 1
    assert compared >= 5


def test_biped_vectors_and_determinism():
    m = nb.Morphology.from_name("male-p50")
    a, b = nb.Biped(m), nb.Biped(m)
    assert a.state_hash() == b.state_hash()
    tg = np.array([0.5, 0.45, 0.6, 0.3, 0.55, 0.4, 0.35])
    for bp in (a, b):
        bp.set_targets(tg)
        bp.step(100)
    assert a.state_hash() == b.state_hash() and a.time == pytest.approx(100 * a.dt)
    pos, quat = a.segment_pose(nb.NB_SEG_WAIST)
    assert pos.shape == (3,) and quat.shape == (4,) and abs(np.linalg.norm(quat) - 1.0) < 1e-9
    com, vel = a.com
    assert com.shape == (3,) and vel.shape == (3,) and 0.3 < com[2] < 1.5
    assert a.joint_angles.shape == (15,) and a.dof_targets.shape == (15,)
    assert set(a.contacts) <= {0, 1}
    d = a.sensors_dict
    assert d["waist_height"] == a.sensors[13] and nb.SENSOR_NAMES[13] == "waist_height"
    # a list works as well as an array; the knee target lands in the servo targets
    c = nb.Biped(m)
    c.set_targets([0.5] * 7)
    assert np.all(np.isfinite(c.dof_targets))
    c.set_dof_target(nb.NB_DOF_KNEE_R, 0.4)
    assert c.dof_targets[nb.NB_DOF_KNEE_R] == pytest.approx(0.4)


def test_controller_inputs_and_scales():
    m = nb.Morphology.from_name("female-p50")
    sc = m.scales()
    assert sc.waist_height > 0 and sc.speed > 0 and sc.length > 0
    s = nb.Biped(m).sensors
    right = nb.controller_inputs(sc, s, 0)
    left = nb.controller_inputs(sc, s, 1)
    assert right.shape == (11,)
    assert right[1] == pytest.approx(s[13] / sc.waist_height)
    assert left[8] == pytest.approx(-s[12] / sc.length) and right[8] == pytest.approx(s[10] / sc.length)


def test_mjcf_export(tmp_path):
    m = nb.Morphology.from_percentiles(nb.MALE, 5, 95, 95)
    assert m.name == "male-h5-w95-b95"
    p = tmp_path / "body.xml"
    m.export_mjcf(str(p))
    assert "<mujoco" in p.read_text()


SEGMENT_SHARES = ("trunk", "waist", "thigh", "shank", "foot", "thigh", "shank", "foot")  # nb_segment order


@pytest.mark.parametrize("name", ["female-p50", "male-p95", "male-h5-w95-b95"])
def test_body_spec(root, name):
    m = nb.Morphology.from_name(name)
    spec = m.body_spec()
    assert isinstance(spec, nb.BodySpec)
    assert spec.seg_size.shape == (8, 3) and spec.seg_inertia.shape == (8, 3) and spec.seg_mass.shape == (8,)
    assert spec.dof_range.shape == (15, 2) and spec.dof_torque.shape == (15,)
    # masses: Table II's shares of the body mass (a paired segment's share split over its two sides)
    table = json.load(open(os.path.join(root, "data", "morphology", "anthropometry.json")))["segments"]
    want = [m.mass_kg * table[s]["mass_share"] / table[s]["count"] for s in SEGMENT_SHARES]
    assert spec.seg_mass.tolist() == pytest.approx(want, rel=1e-12)
    assert spec.seg_mass.sum() == pytest.approx(spec.total_mass, rel=1e-14)
    shares = sum(t["mass_share"] for k, t in table.items() if isinstance(t, dict))
    assert round(shares, 6) == 0.998  # the paper's shares sum to 0.998 of the body mass
    assert spec.total_mass == pytest.approx(shares * m.mass_kg, rel=1e-12)
    # inertias: uniform solid boxes
    x, y, z = spec.seg_size.T
    box = np.stack([y * y + z * z, x * x + z * z, x * x + y * y], axis=1) * spec.seg_mass[:, None] / 12.0
    assert np.allclose(spec.seg_inertia, box, rtol=1e-12, atol=0)
    assert np.all(spec.dof_range[:, 0] <= spec.dof_range[:, 1]) and np.all(spec.dof_torque > 0)
    assert spec.leg_length > 0 and spec.hip_offset > 0 and spec.stature == pytest.approx(0.999 * m.height_m, rel=1e-9)
    # the simulated biped uses exactly this body; the arrays are read-only copies
    b = nb.Biped(m).body_spec()
    for k, v in spec.as_dict().items():
        assert np.array_equal(v, b.as_dict()[k]), k
    with pytest.raises(ValueError):
        spec.seg_mass[0] = 1.0
    with pytest.raises(AttributeError):
        spec.total_mass = 1.0


def test_distance_of_default_and_json():
    tc = nb.TrialConfig()
    assert tc.distance_of == nb.NB_DISTANCE_FOOT_AND_COM
    assert nb.distance_of_str(tc.distance_of) == "hindmost_foot_and_com"
    assert nb.distance_of_str(nb.NB_DISTANCE_HINDMOST_FOOT) == "hindmost_foot"
    assert nb.distance_of_str(7) is None
    paper = nb.TrialConfig.from_json('{"trial": {"distance_of": "hindmost_foot"}}')
    assert paper.distance_of == nb.NB_DISTANCE_HINDMOST_FOOT
    assert json.loads(paper.to_json())["distance_of"] == "hindmost_foot"
    with pytest.raises(nb.SchemaError, match="distance_of"):
        nb.TrialConfig.from_json('{"trial": {"distance_of": "waist"}}')


def test_ground_mask_and_fall_on_touch():
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    assert tc.fall_on_touch == 1
    b = nb.Biped(m, tc.biped)
    assert b.ground_mask == 0  # before the first step
    for _ in range(20):
        b.step()
    assert b.touching == ("foot_r", "foot_l")
    assert b.ground_mask == (1 << nb.NB_SEG_FOOT_R) | (1 << nb.NB_SEG_FOOT_L)
    assert nb.termination_str(nb.NB_TERM_TOUCHED) == "touched"
    with pytest.raises(nb.SchemaError, match="fall_on_touch"):
        nb.TrialConfig.from_json('{"trial": {"fall_on_touch": 1}}')
    assert nb.TrialConfig.from_json('{"trial": {"fall_on_touch": false}}').fall_on_touch == 0


def test_biped_push():
    m = nb.Morphology.from_name("female-p50")
    b = nb.Biped(m)
    mass = m.body_spec().total_mass
    _, v0 = b.com
    b.push(nb.NB_SEG_TRUNK, 30.0, -12.0, 0.0)
    _, v1 = b.com
    assert v1[0] - v0[0] == pytest.approx(30.0 / mass, abs=1e-12)
    assert v1[1] - v0[1] == pytest.approx(-12.0 / mass, abs=1e-12)
    h = b.state_hash()
    with pytest.raises(nb.InvalidArgError, match="segment 8"):
        b.push(8, 1.0, 0.0, 0.0)
    with pytest.raises(nb.InvalidArgError, match="finite"):
        b.push(nb.NB_SEG_TRUNK, math.nan, 0.0, 0.0)
    with pytest.raises(nb.InvalidArgError, match="1001"):
        b.push(nb.NB_SEG_TRUNK, 1001.0, 0.0, 0.0)
    assert b.state_hash() == h  # the refused pushes changed nothing
    tc = nb.TrialConfig()
    assert tc.push_dv_mps == 0.0 and tc.push_period_s == 3.0 and tc.push_seed == 1 and tc.push_trials == 1 and tc.speed_cap_mps == 0.0
    assert tc.upright_bonus_mps == 0.0


def test_knee_mode():
    """The knees' actuation from Python: the servo by default; the extensor knee (3) read from a trial
    config's JSON and written back; a value out of range refused naming the field and the value; on
    extensor knees with targets at the bottom of their range a standing body keeps its knees straight."""
    tc = nb.TrialConfig()
    assert tc.biped.knee_mode == 0 and tc.biped.knee_damping == 0.0
    ext = nb.TrialConfig.from_json('{"trial": {"biped": {"knee_mode": 3, "knee_damping": 0.02}}}')
    assert (ext.biped.knee_mode, ext.biped.knee_damping) == (3, 0.02)
    assert json.loads(ext.to_json())["biped"]["knee_mode"] == 3
    with pytest.raises(nb.SchemaError, match="knee_mode.* = 4"):
        nb.TrialConfig.from_json('{"trial": {"biped": {"knee_mode": 4}}}')
    with pytest.raises(nb.SchemaError, match="knee_mode = 2 with knee_damping = 0"):
        nb.TrialConfig.from_json('{"trial": {"biped": {"knee_mode": 2}}}')
    b = nb.Biped(nb.Morphology.from_name("male-p50"), ext.biped)
    b.set_targets(np.array([0.5, 0.5, 0.5, 0.1, 0.5, 0.5, 0.1]))
    for _ in range(300):
        b.step()
    a = b.joint_angles
    assert a[nb.NB_DOF_KNEE_R] < 0.05 and a[nb.NB_DOF_KNEE_L] < 0.05
