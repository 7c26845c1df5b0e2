"""How much output noise the scripted walker tolerates (issue 13, session 16; a measurement): dagger.py's port of walk.c's
ANK=2 controller (gains ank2-lib), every [0, 1] target plus N(0, SD^2) each tick (before the 0.1 s filter), 30 s trials
under the trial's fall rule, 10 noise seeds per SD. usage: python noise.py CHAMPION"""
import sys, random
sys.argv = [sys.argv[0], sys.argv[1], 'ank2-lib', '0', '/tmp/x']
import os
exec(open(os.path.join(os.path.dirname(os.path.abspath(__file__)), 'dagger.py')).read().split('XA, XPA, YA = [], [], []')[0])
import math
def run(sd, seed):
    rng = random.Random(seed)
    b = nb.Biped(morph, tc.biped); ex = Expert(b.body_spec(), tc.biped.ankle_offset_range); per = int(round(CP / b.dt))
    alpha = 1 - math.exp(-CP / tc.output_tau_s); y7 = [ex.u(list(b.dof_targets)[d], d) for d in C7]; ya = [0.5] * 4; x0 = b.com[0][0]
    while b.time < 30:
        sen = list(b.sensors); u7, ua = ex.act(sen, b.contacts)
        u7 = [min(max(u + rng.gauss(0, sd), 0), 1) for u in u7]; ua = [min(max(u + rng.gauss(0, sd), 0), 1) for u in ua]
        y7 = [y + alpha * (a - y) for y, a in zip(y7, u7)]; ya = [y + alpha * (a - y) for y, a in zip(ya, ua)]
        b.set_targets(y7); b.set_ankle_targets(ya); b.step(per)
        if b.segment_pose(SEG_WAIST)[0][2] < tc.fall_fraction * Z0[0] or (b.ground_mask & ~FEET): break
    return b.time, b.com[0][0] - x0
for sd in (0.0, 0.01, 0.03, 0.05, 0.1):
    T = sorted(run(sd, s)[0] for s in range(10))
    print('noise sd %.2f: upright median %.2f s (min %.2f, max %.2f)' % (sd, T[5], T[0], T[-1]), flush=True)
