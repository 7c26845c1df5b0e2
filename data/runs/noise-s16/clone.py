"""Behaviour cloning of the scripted walker into the minimal network (issue 13, session 16; a measurement, not part of
the library): can a network with no hidden neuron, the topology the rs runs' champions have, drive the walk that
data/runs/scripted-s13/walk.c's SIMBICON-style feedback makes?  usage: python clone.py DUMP... CHAMPION OUT.json [RIDGE]
DUMP: a walk.c built with walkd.patch run with DUMP=1 (the sensors and the unfiltered [0, 1] targets each tick). CHAMPION gives the topology and
the trial settings (rs-male-p50-s1's: the clock at 0.9 Hz with phase resetting, the vestibular sense, the ankles).
Fits each output's logit by ridge least squares on the 18 network inputs (the two biases, the 11 paper inputs, the clock,
the vestibular angles) over both sides' rows, writes the genome, and runs it on the champion's trial (no pushes)."""
import sys, json, math
import numpy as np
import neatbiped as nb
dumps, champ, out = sys.argv[1:-2], sys.argv[-2], sys.argv[-1]
ridge = 1e-3
D = json.load(open(champ)); G = json.loads(json.dumps(D['genome']))
doc = nb.ChampionDocument.load(champ); tc = doc.trial(); m = nb.Morphology.from_name(D['provenance']['morph'])
sc = nb.ControllerScales.for_morph(m)
f = tc.clock_hz * tc.control_period_s
X, Y = [], []
for fn in dumps:
    rows = [l.split()[1:] for l in open(fn) if l.startswith('D ')]
    prev = [-1.0, -1.0]; tick = 0.0; off = 0.0
    for r in rows:
        v = [float(x) for x in r[2:]]
        s, tg = v[:19], v[19:]
        c = s[7:9]
        if c[0] < 0 and prev[0] > 0: tick, off = 0.0, 0.0
        elif c[1] < 0 and prev[1] > 0: tick, off = 0.0, 0.5
        prev = c[:]
        phi = 2 * math.pi * math.fmod(off + tick * f, 1.0); tick += 1
        sn, cs = math.sin(phi), math.cos(phi)
        for side in (0, 1):
            x = list(nb.controller_inputs(sc, s, side))
            sg = 1 if side == 0 else -1
            x += [sg * sn, sg * cs, sg * s[16], s[17], sg * s[18]]
            X.append([1.0, float(sg)] + x)
            # outputs: hip coronal, hip sagittal, knee, spine, ankle sagittal, ankle coronal
            if side == 0: Y.append([tg[1], tg[2], tg[3], tg[0], tg[7], tg[8]])
            else: Y.append([tg[4], tg[5], tg[6], tg[0], tg[9], tg[10]])
X = np.array(X); Y = np.clip(np.array(Y), 0.03, 0.97)
L = np.log(Y / (1 - Y))
W = np.linalg.solve(X.T @ X + ridge * len(X) * np.eye(X.shape[1]), X.T @ L)   # 18 x 6
P = 1 / (1 + np.exp(-(X @ W)))
print('rows %d; rms error per output (u units): %s' % (len(X), ' '.join('%.3f' % e for e in np.sqrt(((P - Y) ** 2).mean(0)))))
print('max |w| %.2f' % np.abs(W).max())
nodes = {n['marker']: n for n in G['nodes']}
ins = [n['marker'] for n in G['nodes'] if n['kind'] in ('bias', 'input')]
outs = [n['marker'] for n in G['nodes'] if n['kind'] == 'output']
have = {(c['from'], c['to']): c for c in G['conns']}
mk = max(c['marker'] for c in G['conns']) + 1
conns = []
for i, a in enumerate(ins):
    for o, b in enumerate(outs):
        c = have.get((a, b))
        if c is None: c = {'marker': mk, 'from': a, 'to': b, 'weight': 0.0, 'born': 0}; mk += 1
        c = dict(c); c['weight'] = float(max(-8, min(8, W[i, o]))); c.pop('enabled', None); conns.append(c)
G['conns'] = conns   # the minimal topology: every bias and input to every output, nothing else
json.dump(G, open(out, 'w'))
g = nb.Genome.from_json(json.dumps(G))
tc.push_trials = 1; tc.push_dv_mps = 0; tc.push_reseed = 0; tc.duration_s = 30; tc.unassisted_duration_s = 30
r = nb.run_trial(g, m, tc, 0.0)
print('cloned network: %.2f m in %.2f s (%s)' % (r.distance_m, r.duration_s, r.termination))
