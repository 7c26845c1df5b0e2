"""A champion's trajectory family (session 15; a measurement): its own recorded trial, then the same trial under 40
schedules of 0.001 m/s pushes a second (seeds 1-40), the median and quartiles of the time upright. usage: python
push_family.py CHAMPION... (needs the Python binding: make python)"""
import sys, json, neatbiped as nb
for ch in sys.argv[1:]:
    d = json.load(open(ch)); doc = nb.ChampionDocument.load(ch); tc = doc.trial(); g = doc.genome()
    m = nb.Morphology.from_name(d['provenance']['morph'])
    tc.push_reseed = 0; tc.push_trials = 1
    base = nb.run_trial(g, m, tc, 0.0)
    tc.push_dv_mps = 0.001; tc.push_period_s = 1.0
    T = []
    for s in range(1, 41):
        tc.push_seed = s
        r = nb.run_trial(g, m, tc, 0.0); T.append((r.duration_s, r.distance_m))
    t = sorted(x[0] for x in T); dd = sorted(x[1] for x in T)
    print('%s: own trial %.2f s %.2f m; under 40 schedules of 0.001 m/s pushes a second: upright median %.2f s (quartiles %.2f-%.2f), distance median %.2f m, trial length %.0f s' % (
        ch, base.duration_s, base.distance_m, t[20], t[10], t[30], dd[20], tc.duration_s))
