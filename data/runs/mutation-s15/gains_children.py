"""The same question for the scripted walker (../scripted-s13/walk.c, ANK=2, gains ank2-lib): how far do its 21 gains,
each perturbed by N(0, SIGMA^2), land from it? usage: python gains_children.py WALK N SEED SIGMA [SECONDS]"""
import subprocess, sys, random, os
walk, N, seed, sg = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
T = sys.argv[5] if len(sys.argv) > 5 else '30'
here = os.path.dirname(os.path.abspath(__file__))
G = [float(x) for x in open(os.path.join(here, '..', 'scripted-s13', 'gains.txt')).read().split('ank2-lib:')[1].split('\n')[0].split()]
env = dict(os.environ, ANK='2')
def run(g):
    o = subprocess.run([walk, T, '0.196', '0'] + ['%.17g' % x for x in g], capture_output=True, text=True, env=env).stdout.split()
    return float(o[0]), float(o[1])
p = run(G)
print('parent: %.2f s, %.2f m' % (p[1], p[0]))
random.seed(seed)
R = [run([x + sg * random.gauss(0, 1) for x in G]) for _ in range(N)]
t = sorted(r[1] for r in R); q = lambda x: t[min(len(t) - 1, int(x * len(t)))]
print('children (sigma %g), %d: upright >= parent %.1f %%, >= 0.5 of it %.1f %%; median %.2f s (quartiles %.2f-%.2f)' % (
    sg, N, 100 * sum(x >= p[1] - 1e-9 for x in t) / N, 100 * sum(x >= 0.5 * p[1] for x in t) / N, q(.5), q(.25), q(.75)))
