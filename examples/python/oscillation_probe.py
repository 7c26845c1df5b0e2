#!/usr/bin/env python3
"""Where a champion's 7 Hz flip-flop comes from: the network alone, or the loop through the body.

    python3 examples/python/oscillation_probe.py CHAMPION.json [--ticks 150]

Runs the champion's controller on its own body (its recorded morphology and trial settings) in a
plain control loop, four ways: closed loop as in a trial; with the hip sagittal angle inputs held
at their standing values; with the hip coronal and sagittal angle inputs held; with the foot
contacts held. For each it prints how often the hip sagittal targets reverse direction (a period-2
oscillation reverses at every tick) and how far the CoM went. It also steps the controller with
every sensor held at the standing pose, the body frozen: if the targets settle there, the
oscillation is not the network's own but runs through the body."""
import argparse

import numpy as np

import neatbiped as nb

HELD = (("closed loop", ()),
        ("hip sagittal angles held", ("joint_hip_r_sagittal", "joint_hip_l_sagittal")),
        ("hip angles held", ("joint_hip_r_coronal", "joint_hip_r_sagittal", "joint_hip_l_coronal",
                             "joint_hip_l_sagittal")),
        ("contacts held", ("contact_r", "contact_l")))


def reversals(x):
    """Ticks at which x changes direction."""
    return int(np.sum(np.diff(np.sign(np.diff(x))) != 0))


def new_state(c):
    """The champion's controller state with its recorded output filter, clock and phase resetting, as in its trial."""
    state = nb.ControllerState(nb.Controller(c.genome), nb.ControllerScales.for_morph(c.morph))
    state.set_filter(c.trial.output_tau_s, c.trial.control_period_s)
    state.set_clock(c.trial.clock_hz, c.trial.control_period_s)
    state.set_clock_reset(c.trial.clock_reset)
    return state


def loop(c, held, ticks):
    body = nb.Biped(c.morph, c.trial.biped)
    state = new_state(c)
    rest = body.sensors
    idx = [nb.SENSOR_NAMES.index(n) for n in held]
    steps = int(round(c.trial.control_period_s / body.dt))
    targets = []
    for _ in range(ticks):
        s = body.sensors
        s[idx] = rest[idx]
        y = state.step(s)
        targets.append(y)
        body.set_targets(y)
        for _ in range(steps):
            body.step()   # UnstableError ends the probe: not expected of a shipped champion
    return np.array(targets), body.com[0][0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("champion")
    ap.add_argument("--ticks", type=int, default=150)
    a = ap.parse_args()
    if a.ticks < 3:
        ap.error("--ticks >= 3")
    c = nb.load_champion(a.champion)
    if c.morph is None or c.trial is None:
        ap.error("%s records no morphology or trial settings (a champion file written by evolve is needed)" % a.champion)
    r, l = nb.TARGET_NAMES.index("hip_r_sagittal"), nb.TARGET_NAMES.index("hip_l_sagittal")

    state = new_state(c)
    rest = nb.Biped(c.morph, c.trial.biped).sensors
    frozen = np.array([state.step(rest) for _ in range(a.ticks)])
    tail = frozen[a.ticks // 2:]
    print("%s on %s, %d control ticks" % (a.champion, c.morph.name, a.ticks))
    print("  body frozen at the standing pose: targets move by %.4f per tick at most (second half)"
          % float(np.abs(np.diff(tail, axis=0)).max()))
    for label, held in HELD:
        t, x = loop(c, held, a.ticks)
        print("  %-26s hip sagittal target reversals: right %3d, left %3d of %d ticks; CoM x %.2f m"
              % (label, reversals(t[:, r]), reversals(t[:, l]), a.ticks, x))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
