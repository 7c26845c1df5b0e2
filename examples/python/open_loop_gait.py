#!/usr/bin/env python3
"""Can this body walk at all? A hand-parameterised open-loop sine gait on the Bullet biped.

Not a controller of the paper's kind (no network, no sensors: a clock drives the 7 controlled
joints) and never shipped as a champion. It answers one question before any evolution is blamed or
praised: with the paper's joint ranges, torque limits and our physics, does some rhythm of the
controlled joints carry the body forward, unassisted, touching the ground with its feet only?

Per side (the left half a period later): hip coronal 0.5 + oc + ac sin(q + phc), hip sagittal
0.5 + oh + ah sin(q), knee ok + ak max(0, sin(q + phk)), spine 0.5 + asp sin(ph); q = 2 pi t / T,
all in the controller's [0, 1] output units, clipped. The trial's rules decide: a fall (waist CoM
below half its start height) or any segment other than the feet on the ground ends it; d is the
hindmost foot's travel capped by the CoM's.

    open_loop_gait.py                      # the stored gait on male-p50, physics v2 (found by --search 3000)
    open_loop_gait.py --physics v1         # the gait stored for physics v1, on v1
    open_loop_gait.py --search 3000 --seed 2 --morph male-p50
Measured (male-p50, 15 s): physics v1, 4.04 m, feet only, 0.27 m/s with straight knees and a wide
lateral sway; physics v2 (the default), 1.04 m. A gait found this way is tuned to one physics: the v1
gait covers 0.05 m on v2 (and 0.47 m on v1 with 8 solver iterations instead of 10).
"""
import argparse
import json
import math
import random

import numpy as np

import neatbiped as nb

# (T, ah, oh, ak, ok, phk, ac, oc, phc, asp): --search 3000 --seed 2 on male-p50, per physics
STORED = {
    "v1": [0.7175351906631315, 0.1932994911404105, 0.24464573341374923, 0.1660919500084971,
           -0.22878056415046433, -1.1000078918470098, 0.5102284833794469, -0.039506160588862055,
           -3.192507734162777, -0.16606372097565775],
    "v2": [0.5100338361083918, 0.18352246626117458, 0.13593964403130615, 0.3472656922189376,
           -0.1420600265336214, -0.6358029232321756, 0.47719547966958475, 0.037603721359385577,
           -3.0500119560746377, 0.07311001849506285],
}
FEET = (1 << nb.NB_SEG_FOOT_R) | (1 << nb.NB_SEG_FOOT_L)


def targets(p, t):
    T, ah, oh, ak, ok, phk, ac, oc, phc, asp = p
    ph = 2 * math.pi * t / T
    tg = np.empty(nb.NUM_TARGETS)
    tg[0] = 0.5 + asp * math.sin(ph)
    for side in (0, 1):
        q = ph + side * math.pi
        tg[1 + 3 * side] = 0.5 + oc + ac * math.sin(q + phc)
        tg[2 + 3 * side] = 0.5 + oh + ah * math.sin(q)
        tg[3 + 3 * side] = ok + ak * max(0.0, math.sin(q + phk))
    return np.clip(tg, 0.0, 1.0)


def run(p, morph, tc, seconds):
    """(distance m, seconds survived, why it ended) under the trial's rules, harness off."""
    b = nb.Biped(morph, tc.biped)
    steps = int(round(tc.control_period_s / b.dt))

    def hindmost():
        return min(b.segment_pose(nb.NB_SEG_FOOT_R)[0][0], b.segment_pose(nb.NB_SEG_FOOT_L)[0][0])
    f0, c0 = hindmost(), b.com[0][0]
    w0 = b.segment_pose(nb.NB_SEG_WAIST)[0][2]
    d, t = 0.0, 0.0
    while t < seconds - 1e-9:
        b.set_targets(targets(p, t))
        for _ in range(steps):
            b.step()
            if b.segment_pose(nb.NB_SEG_WAIST)[0][2] < tc.fall_fraction * w0:
                return d, b.time, "fell"
            if b.ground_mask & ~FEET:
                return d, b.time, "touched"
            d = min(hindmost() - f0, b.com[0][0] - c0)
        t += tc.control_period_s
    return d, b.time, "time"


def search(n, seed, morph, tc, seconds):
    rng = random.Random(seed)
    lo = [0.5, 0, -0.3, 0, 0.1, -math.pi, 0, -0.3, -math.pi, 0]
    hi = [1.6, 0.5, 0.3, 0.6, 0.4, math.pi, 0.4, 0.3, math.pi, 0.3]
    best, bp = -1e9, None
    for i in range(n):
        if bp is None or i < n // 3 or rng.random() < 0.2:
            p = [rng.uniform(a, b) for a, b in zip(lo, hi)]
        else:
            p = [x + rng.gauss(0, 0.05) * (0.3 if k == 0 else 1) for k, x in enumerate(bp)]
        d, t, _ = run(p, morph, tc, seconds)
        if d + 0.05 * t > best:  # distance, and survival as a tie-breaker early on
            best, bp = d + 0.05 * t, p
            print("%5d  %.3f m in %.2f s" % (i, d, t), flush=True)
    return bp


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--morph", default="male-p50")
    ap.add_argument("--seconds", type=float, default=15.0)
    ap.add_argument("--search", type=int, default=0, help="random search + hill climb of N trials")
    ap.add_argument("--seed", type=int, default=2)
    ap.add_argument("--physics", choices=("v1", "v2"), default="v2", help="the biped's physics (default v2)")
    a = ap.parse_args()
    morph = nb.Morphology.from_name(a.morph)
    tc = nb.TrialConfig()
    if a.physics == "v1":
        tc.biped = nb.BipedConfig.v1()
    p = search(a.search, a.seed, morph, tc, a.seconds) if a.search > 0 else STORED[a.physics]
    d, t, why = run(p, morph, tc, a.seconds)
    print("open-loop gait on %s: walked %.2f m in %.2f s, ended: %s" % (a.morph, d, t, why))
    print("parameters:", json.dumps(p))


if __name__ == "__main__":
    main()
