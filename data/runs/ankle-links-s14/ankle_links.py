"""Cross-entropy search over linear ankle links added to an evolved champion (issue 13, session 14; a measurement, not part
of the library): can any input -> ankle feedback keep a stepping gait up longer?

usage: python ankle_links.py CHAMPION ITERATIONS SEED SECONDS [SD0]
The champion (a 4-output genome) gets the ankles' two outputs as evolve --from does (hidden markers up by 2, the outputs
unconnected), then links from 9 sources (the bias, the side bias, the CoM's forward and lateral speed, the own foot's
forward and lateral offset, its contact, the waist's roll and pitch) into each ankle output, 18 weights, drawn from a
diagonal Gaussian (mean 0, SD SD0, default 1); 40 samples a generation, the 8 best refit it. Trials: the champion's
recorded settings with trial.ankle_outputs 1 and fall_fraction 0.75, SECONDS long, harness off; a sample scores its time
upright plus 0.1 x its distance credited at 0.3 m/s. Prints the unlinked trial, then per generation the best sample and
the best ever. Needs the Python binding (make py-test builds it).
"""
import json, sys, random, math
import neatbiped as nb
champ, iters, seed, T = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
d = json.load(open(champ))
g0 = d['genome']; ni = g0['num_inputs']; nf = 2 + ni + 4
SRC = [0, 1, 2 + 2, 2 + 3, 2 + 7, 2 + 8, 2 + 9, 2 + 13, 2 + 14]   # bias, side bias, vx, vy, foot x, foot y, own contact, roll, pitch
def genome(ws):
    g = json.loads(json.dumps(g0))
    for n in g['nodes']:
        if n['marker'] >= nf: n['marker'] += 2
    for c in g['conns']:
        if c['from'] >= nf: c['from'] += 2
        if c['to'] >= nf: c['to'] += 2
    g['nodes'] = g['nodes'][:nf] + [{'marker': nf, 'kind': 'output', 'born': 0}, {'marker': nf + 1, 'kind': 'output', 'born': 0}] + g['nodes'][nf:]
    g['num_outputs'] = 6
    m = max(c['marker'] for c in g['conns']) + 1
    k = 0
    for o in (nf, nf + 1):
        for s in SRC:
            if ws[k] != 0.0:
                g['conns'].append({'marker': m, 'from': s, 'to': o, 'weight': ws[k], 'born': 0}); m += 1
            k += 1
    return nb.Genome.from_json(json.dumps(g))
morph = nb.Morphology.from_name(d['provenance']['morph'])
doc = nb.ChampionDocument.load(champ)
tc = doc.trial()
tc.ankle_outputs = 1
tc.fall_fraction = 0.75
tc.duration_s = T; tc.unassisted_duration_s = T
def score(ws):
    r = nb.run_trial(genome(ws), morph, tc, 0.0)
    return r.duration_s + 0.1 * min(r.distance_m, 0.3 * r.duration_s), r
base = score([0.0] * (2 * len(SRC)))
print('no links: %.2f s %.2f m' % (base[1].duration_s, base[1].distance_m), flush=True)
random.seed(seed)
D = 2 * len(SRC); mu = [0.0] * D; sd = [float(sys.argv[5]) if len(sys.argv) > 5 else 1.0] * D
best = (base[0], [0.0] * D, base[1])
for it in range(iters):
    pop = []
    for _ in range(40):
        ws = [random.gauss(mu[i], sd[i]) for i in range(D)]
        s, r = score(ws)
        pop.append((s, ws, r))
    pop.sort(key=lambda x: -x[0])
    el = pop[:8]
    if el[0][0] > best[0]: best = el[0]
    mu = [sum(e[1][i] for e in el) / 8 for i in range(D)]
    sd = [max(0.01, math.sqrt(sum((e[1][i] - mu[i]) ** 2 for e in el) / 8)) for i in range(D)]
    print('%d best %.2f s %.2f m (ever %.2f s %.2f m)' % (it, el[0][2].duration_s, el[0][2].distance_m, best[2].duration_s, best[2].distance_m), flush=True)
print('weights', ' '.join('%.3f' % w for w in best[1]))
