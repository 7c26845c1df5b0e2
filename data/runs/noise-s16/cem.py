"""Cross-entropy search over an evolved network's connection weights (issue 13, session 16; a measurement, not part of
the library). usage: python cem.py CHAMPION OUTDIR SEED GENS [POP ELITE SIGMA K SECONDS NPROC FLOOR]
The champion's topology stays; its enabled connection weights are the search space. Each generation draws POP weight
vectors from N(mean, diag(sd^2)), scores each as the mean fitness of K trials of SECONDS s under the champion's own trial
settings with tiny pushes whose schedules change every generation (push_seed = 1000 * SEED + K * gen, the same for every
candidate of the generation), and refits mean and sd to the ELITE best (sd floored at FLOOR, default 0.01). The mean itself is scored
too, each generation, on the same pushes (ZERO=1 in the environment: the search starts from weights 0, the
champion giving only the topology), and written as a genome (OUTDIR/mean_gNNN.json) with the log (OUTDIR/cem.log)."""
import json, sys, random, math, os, time
from multiprocessing import Pool
import neatbiped as nb
champ, out, seed, gens = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
POP = int(sys.argv[5]) if len(sys.argv) > 5 else 48
EL = int(sys.argv[6]) if len(sys.argv) > 6 else 12
SG = float(sys.argv[7]) if len(sys.argv) > 7 else 0.1
K = int(sys.argv[8]) if len(sys.argv) > 8 else 4
SEC = float(sys.argv[9]) if len(sys.argv) > 9 else 30.0
NP = int(sys.argv[10]) if len(sys.argv) > 10 else 1
FLOOR = float(sys.argv[11]) if len(sys.argv) > 11 else 0.01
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
    log = open(os.path.join(out, 'cem.log'), 'a')
    rng = random.Random(seed)
    mu = [0.0 if os.environ.get('ZERO') else G0['conns'][i]['weight'] for i in IDX]; sd = [SG] * len(IDX)
    pool = Pool(NP, initializer=setup)
    print('# %s: %d weights, pop %d, elite %d, sigma %.3f, K %d, %.0f s, seed %d' % (champ, len(IDX), POP, EL, SG, K, SEC, seed), file=log, flush=True)
    for gen in range(gens):
        t0 = time.time(); ps = (1000 * seed + K * gen) % 2147483647 or 1
        W = [[m + s * rng.gauss(0, 1) for m, s in zip(mu, sd)] for _ in range(POP)]
        R = pool.map(score, [(w, ps) for w in [mu] + W])
        rm, R = R[0], R[1:]
        order = sorted(range(POP), key=lambda i: -R[i][0])
        E = [W[i] for i in order[:EL]]
        mu = [sum(e[j] for e in E) / EL for j in range(len(mu))]
        sd = [max(FLOOR, math.sqrt(sum((e[j] - mu[j]) ** 2 for e in E) / EL)) for j in range(len(mu))]
        F = sorted(r[0] for r in R)
        print('gen %3d  mean-genome f %.3f (%.2f s %.2f m)  pop best %.3f (%.2f s)  median %.3f  elite min %.3f  sd %.4f  %.0f s' % (
            gen, rm[0], rm[1], rm[2], R[order[0]][0], R[order[0]][1], F[POP // 2], R[order[EL - 1]][0],
            sum(sd) / len(sd), time.time() - t0), file=log, flush=True)
        json.dump({'schema': 'neatbiped.genome-cem', 'source': champ, 'gen': gen, 'genome': genome(mu),
                   'best': genome(W[order[0]])}, open(os.path.join(out, 'mean_g%03d.json' % gen), 'w'))
