"""An evolution strategy over an evolved network's connection weights (issue 13, session 16; a measurement, not part of
the library): Salimans et al. 2017's ES, antithetic pairs, centred ranks, Adam. It climbs the Gaussian-smoothed fitness,
the expectation over weight noise of sd SIGMA and over pushes, not one lucky trajectory.
usage: python es.py CHAMPION OUTDIR SEED GENS [PAIRS SIGMA LR K SECONDS NPROC]
Each candidate's score is the mean fitness of K trials of SECONDS s under the champion's trial settings with tiny pushes
whose schedules change every generation (the same for every candidate of the generation). The centre is scored too,
each generation, on those pushes and written as OUTDIR/mean_gNNN.json, with the log OUTDIR/es.log."""
import json, sys, random, math, os, time
from multiprocessing import Pool
import neatbiped as nb
champ, out, seed, gens = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
PAIRS = int(sys.argv[5]) if len(sys.argv) > 5 else 24
SG = float(sys.argv[6]) if len(sys.argv) > 6 else 0.05
LR = float(sys.argv[7]) if len(sys.argv) > 7 else 0.02
K = int(sys.argv[8]) if len(sys.argv) > 8 else 4
SEC = float(sys.argv[9]) if len(sys.argv) > 9 else 30.0
NP = int(sys.argv[10]) if len(sys.argv) > 10 else 1
D = json.load(open(champ))
G0 = D['genome']
IDX = [i for i, c in enumerate(G0['conns']) if c.get('enabled', True)]
_w = {}
def setup():
    doc = nb.ChampionDocument.load(champ)
    _w['tc'] = doc.trial(); _w['m'] = nb.Morphology.from_name(D['provenance']['morph'])
    _w['tc'].duration_s = SEC; _w['tc'].unassisted_duration_s = SEC
    _w['tc'].push_reseed = 0; _w['tc'].push_trials = K
    if _w['tc'].push_dv_mps <= 0: _w['tc'].push_dv_mps = 0.001; _w['tc'].push_period_s = 1.0
def genome(w):
    g = json.loads(json.dumps(G0))
    for i, x in zip(IDX, w): g['conns'][i]['weight'] = max(-8.0, min(8.0, x))
    return g
def score(a):
    w, ps = a
    tc = _w['tc']; tc.push_seed = ps
    r = nb.run_trial(nb.Genome.from_json(json.dumps(genome(w))), _w['m'], tc, 0.0)
    return r.fitness, r.duration_s, r.distance_m
if __name__ == '__main__':
    os.makedirs(out, exist_ok=True)
    log = open(os.path.join(out, 'es.log'), 'a')
    rng = random.Random(seed)
    th = [G0['conns'][i]['weight'] for i in IDX]; n = len(th)
    m1 = [0.0] * n; m2 = [0.0] * n; b1, b2 = 0.9, 0.999
    pool = Pool(NP, initializer=setup)
    print('# %s: %d weights, %d pairs, sigma %.3f, lr %.3f, K %d, %.0f s, seed %d' % (champ, n, PAIRS, SG, LR, K, SEC, seed), file=log, flush=True)
    for gen in range(gens):
        t0 = time.time(); ps = (1000 * seed + K * gen) % 2147483647 or 1
        E = [[rng.gauss(0, 1) for _ in range(n)] for _ in range(PAIRS)]
        C = [th]
        for e in E:
            C.append([t + SG * x for t, x in zip(th, e)]); C.append([t - SG * x for t, x in zip(th, e)])
        R = pool.map(score, [(w, ps) for w in C])
        rc, R = R[0], R[1:]
        f = [r[0] for r in R]; order = sorted(range(len(f)), key=lambda i: f[i])
        rk = [0.0] * len(f)
        for r, i in enumerate(order): rk[i] = r / (len(f) - 1) - 0.5
        g = [0.0] * n
        for p, e in enumerate(E):
            d = rk[2 * p] - rk[2 * p + 1]
            for j in range(n): g[j] += d * e[j]
        g = [x / (2 * PAIRS * SG) for x in g]
        tt = gen + 1
        for j in range(n):
            m1[j] = b1 * m1[j] + (1 - b1) * g[j]; m2[j] = b2 * m2[j] + (1 - b2) * g[j] * g[j]
            th[j] += LR * (m1[j] / (1 - b1 ** tt)) / (math.sqrt(m2[j] / (1 - b2 ** tt)) + 1e-8)
        F = sorted(f)
        print('gen %3d  centre f %.3f (%.2f s %.2f m)  pop best %.3f  median %.3f  mean %.3f  upright median %.2f s  %.0f s' % (
            gen, rc[0], rc[1], rc[2], F[-1], F[len(F) // 2], sum(F) / len(F), sorted(r[1] for r in R)[len(R) // 2],
            time.time() - t0), file=log, flush=True)
        json.dump({'schema': 'neatbiped.genome-es', 'source': champ, 'gen': gen, 'genome': genome(th)},
                  open(os.path.join(out, 'mean_g%03d.json' % gen), 'w'))
