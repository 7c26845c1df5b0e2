"""How far a mutated child lands from its parent (issue 13, session 15; a measurement, not part of the library).

usage: python children.py CHAMPION N SEED [PERTURB REPLACE SIGMA]
Draws N children of the champion's genome by NEAT's weight mutation alone, as lib/neat/genome.c's nb__mutate_weights
does it for a child whose weights are mutated: each connection gene is replaced by U(-0.1, 0.1) with chance REPLACE,
else perturbed by N(0, SIGMA^2) with chance PERTURB (the newest 20 % of the genes, by marker, at twice those chances),
weights clamped to [-8, 8]; defaults the library's (0.9, 0.1, sqrt(0.1)). Each child runs the champion's own recorded
trial (harness off). Prints the parent's result and the children's: the share that score at least the parent's fitness,
at least 0.9 and 0.5 of it, and the median and quartiles of their fitness, time upright and distance.
Needs the Python binding (make python).
"""
import json, sys, random, math
import neatbiped as nb
champ, N, seed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
PP = float(sys.argv[4]) if len(sys.argv) > 4 else 0.9
PR = float(sys.argv[5]) if len(sys.argv) > 5 else 0.1
SG = float(sys.argv[6]) if len(sys.argv) > 6 else math.sqrt(0.1)
d = json.load(open(champ))
g0 = d['genome']
morph = nb.Morphology.from_name(d['provenance']['morph'])
tc = nb.ChampionDocument.load(champ).trial()
def run(g):
    return nb.run_trial(nb.Genome.from_json(json.dumps(g)), morph, tc, 0.0)
p = run(g0)
print('parent: fitness %.3f, %.2f s, %.2f m; %d connection genes' % (p.fitness, p.duration_s, p.distance_m, len(g0['conns'])))
random.seed(seed)
conns = sorted(range(len(g0['conns'])), key=lambda i: g0['conns'][i]['marker'])
first_new = len(conns) - int(math.ceil(0.2 * len(conns)))
res = []
for k in range(N):
    g = json.loads(json.dumps(g0))
    for rank, i in enumerate(conns):
        f = 2.0 if rank >= first_new else 1.0
        pr, pp = min(1.0, PR * f), PP * f
        u = random.random()
        c = g['conns'][i]
        if u < pr: c['weight'] = (2 * random.random() - 1) * 0.1
        elif u < pr + pp: c['weight'] = max(-8.0, min(8.0, c['weight'] + SG * random.gauss(0, 1)))
    r = run(g)
    res.append((r.fitness, r.duration_s, r.distance_m))
def q(v, x): v = sorted(v); return v[min(len(v) - 1, int(x * len(v)))]
F = [r[0] for r in res]; T = [r[1] for r in res]; D = [r[2] for r in res]
print('children (perturb %.2f, replace %.3f, sigma %.3f), %d: fitness >= parent %.1f %%, >= 0.9 %.1f %%, >= 0.5 %.1f %%' % (
    PP, PR, SG, N, 100 * sum(f >= p.fitness for f in F) / N, 100 * sum(f >= 0.9 * p.fitness for f in F) / N,
    100 * sum(f >= 0.5 * p.fitness for f in F) / N))
print('  fitness median %.3f (quartiles %.3f-%.3f); upright median %.2f s (%.2f-%.2f); distance median %.2f m (%.2f-%.2f)' % (
    q(F, .5), q(F, .25), q(F, .75), q(T, .5), q(T, .25), q(T, .75), q(D, .5), q(D, .25), q(D, .75)))
