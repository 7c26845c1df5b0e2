#!/usr/bin/env python3
"""Plot a replay with matplotlib (Agg backend, saved as a PNG): joint angles, controller targets,
foot contacts and the body's path, recorded at every control tick of one trial.

    python3 examples/python/plot_replay.py GENOME.json [--morph NAME] [--harness 0]
                                           [--seconds 15] [--out replay.png]

A champion file's own morphology and trial settings are the defaults (as for build/bin/replay), so
the plot shows the trial that was measured; otherwise female-p50 and the library's defaults.
Without GENOME a minimal genome is used (it falls quickly, but the plot shows every channel)."""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import neatbiped as nb  # noqa: E402


def record(genome, morph, harness, seconds, tc=None):
    tc = tc if tc is not None else nb.TrialConfig()
    if seconds:
        tc.duration_s = seconds
    trial = nb.Trial(genome, morph, tc, harness)
    biped = trial.biped
    rows = []

    def sample():
        pos, _ = biped.com
        feet = [biped.segment_pose(s)[0] for s in (nb.NB_SEG_FOOT_R, nb.NB_SEG_FOOT_L)]
        rows.append((biped.time, biped.joint_angles, trial.targets, pos, feet, biped.contacts))

    sample()
    while not trial.tick():
        sample()
    sample()
    t = np.array([r[0] for r in rows])
    return dict(t=t, angles=np.array([r[1] for r in rows]), targets=np.array([r[2] for r in rows]),
                com=np.array([r[3] for r in rows]), foot_r=np.array([r[4][0] for r in rows]),
                foot_l=np.array([r[4][1] for r in rows]), contacts=np.array([r[5] for r in rows]),
                result=trial.result)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("genome", nargs="?")
    ap.add_argument("--morph", default=None, help="default: the champion's own, else female-p50")
    ap.add_argument("--harness", type=float, default=0.0)
    ap.add_argument("--seconds", type=float, default=0.0)
    ap.add_argument("--out", default="replay.png")
    a = ap.parse_args()

    morph, tc = None, None
    if a.genome:
        champ = nb.load_champion(a.genome)
        genome, morph, tc = champ.genome, champ.morph, champ.trial
    else:
        genome = nb.Genome.minimal(nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS), 1)
    if a.morph or morph is None:
        morph = nb.Morphology.from_name(a.morph or "female-p50")
    d = record(genome, morph, a.harness, a.seconds, tc)
    r = d["result"]

    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=False)
    for name in ("hip_r_sagittal", "knee_r", "hip_l_sagittal", "knee_l"):
        ax[0].plot(d["t"], np.degrees(d["angles"][:, nb.DOF_NAMES.index(name)]), label=name)
    ax[0].set_ylabel("joint angle (deg)")
    ax[0].legend(loc="upper right", fontsize=8)
    for j, name in enumerate(nb.TARGET_NAMES):
        ax[1].step(d["t"], d["targets"][:, j], where="post", label=name)
    ax[1].set_ylabel("target (0..1)")
    ax[1].legend(loc="upper right", fontsize=7, ncol=2)
    ax[2].step(d["t"], d["contacts"][:, 0] + 0.05, where="post", label="right foot")
    ax[2].step(d["t"], d["contacts"][:, 1] - 0.05, where="post", label="left foot")
    ax[2].set_ylabel("contact")
    ax[2].set_xlabel("time (s)")
    ax[2].legend(loc="upper right", fontsize=8)
    ax[3].plot(d["com"][:, 0], d["com"][:, 1], label="CoM")
    ax[3].plot(d["foot_r"][:, 0], d["foot_r"][:, 1], ".", ms=3, label="right foot")
    ax[3].plot(d["foot_l"][:, 0], d["foot_l"][:, 1], ".", ms=3, label="left foot")
    ax[3].set_xlabel("x (m, walking direction)")
    ax[3].set_ylabel("y (m)")
    ax[3].axis("equal")
    ax[3].legend(loc="upper right", fontsize=8)
    fig.suptitle("%s on %s: %.2f m in %.2f s (%s)" % (a.genome or "minimal genome", morph.name, r.distance_m,
                                                      r.duration_s, r.termination_str))
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print("wrote %s (%d ticks)" % (a.out, len(d["t"])))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
