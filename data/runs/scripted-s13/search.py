"""Cross-entropy search (Rubinstein 1999) over the gains of walk.c's scripted controller (session 13, issue 13).

usage: python3 search.py SEED HIP_RANGE ITERATIONS NPARAM [SECONDS]
Samples 60 gain vectors a generation from a diagonal Gaussian, keeps the 10 best, refits; the first NPARAM
gains are searched (14, 16, 20 or 21: see walk.c), the rest held at 0. A gain vector's score is the mean,
over a trial without pushes and one with 0.01 m/s pushes every 3 s, of its distance credited at most at
0.4 m/s (min(d, 0.4 t), the speed cap of docs/model.md): a walk of 0.4 m/s that stays up scores 0.4 T.
Environment: WALK (the binary, default ./walk), FIX (comma-separated 1-based gain numbers held at 0 while the rest
of the first NPARAM are searched, e.g. FIX=19,20 for no coronal ankle feedback) and whatever walk.c reads (MP, SF, HT, HAX, ANK, PER, FTAU);
OUT names a file that gets the best gains after every generation. Session 16: with NOISE (walk.c's output noise, sd in
[0, 1] units) a gain vector's score is instead the mean over NK (default 3) trials without pushes, each under its own
noise, seeds gen * NK + k + 1, new every generation; INIT names a gains.txt line to start the search from (its gains
the mean, sd a tenth of each gain's box). Prints one line a generation: its best
score, then walk's output for the two trials (distance m, time s, fell 1/0, ...)."""
import math, os, random, subprocess, sys

seed, hr, iters, npar = int(sys.argv[1]), sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
T = sys.argv[5] if len(sys.argv) > 5 else "30"
random.seed(seed)
wide = float(hr) >= 0.3
lo = [0, -1, -1, 0, -1, -1, 0.05, 0.3, -0.1, -1, -1, -2, -2, 0, -3, -3, -3, -3, -3, -3, -4]
hi = [float(hr) if wide else 0.2, 2, 1, float(hr) if wide else 0.2, 1, 1, 0.5, 1.0, 0.2, 2, 1, 2, 2, 0.8, 3, 3, 3, 3, 3, 3, 4]
lo, hi = lo[:npar], hi[:npar]
for k in os.environ.get("FIX", "").split(","):
    if k.strip():
        lo[int(k) - 1] = hi[int(k) - 1] = 0.0
mu = [(a + b) / 2 for a, b in zip(lo, hi)]
sd = [(b - a) / 3 for a, b in zip(lo, hi)]
if os.environ.get("INIT"):
    here = os.path.dirname(os.path.abspath(__file__))
    g = [l for l in open(os.path.join(here, "gains.txt")) if l.startswith(os.environ["INIT"] + ":")][0]
    mu = [float(x) for x in g.split(":")[1].split()][:npar]
    sd = [(b - a) / 10 for a, b in zip(lo, hi)]
NOISE, NK = os.environ.get("NOISE"), int(os.environ.get("NK", "3"))
walk = os.environ.get("WALK", "./walk")

def trial(p, pdv, nseed=None):
    full = ["%.4f" % x for x in p] + ["0"] * (21 - len(p))
    env = dict(os.environ)
    if nseed is not None: env["NSEED"] = str(nseed)
    else: env.pop("NOISE", None)
    o = subprocess.run([walk, T, hr, pdv] + full, capture_output=True, text=True, check=True, env=env).stdout.split()
    d, t = float(o[0]), float(o[1])
    return min(max(d, 0), 0.4 * t), o

best = (-1, None, None, None)
for it in range(iters):
    pop = []
    for k in range(60):
        p = [min(max(random.gauss(m, s), a), b) for m, s, a, b in zip(mu, sd, lo, hi)]
        if NOISE:
            R = [trial(p, "0", it * NK + k + 1) for k in range(NK)]
            pop.append((sum(r[0] for r in R) / NK, p, R[0][1], R[-1][1]))
            continue
        f, o = trial(p, "0")
        f2, o2 = trial(p, "0.01")
        pop.append(((f + f2) / 2, p, o, o2))
    pop.sort(key=lambda x: -x[0])
    el = pop[:10]
    mu = [sum(e[1][i] for e in el) / 10 for i in range(npar)]
    sd = [max(math.sqrt(sum((e[1][i] - mu[i]) ** 2 for e in el) / 10), 0.01 * (hi[i] - lo[i])) for i in range(npar)]
    if el[0][0] > best[0]:
        best = el[0]
    if os.environ.get("OUT"):
        open(os.environ["OUT"], "w").write(" ".join("%.4f" % x for x in best[1]) + "\n")
    print(it, "%.2f" % el[0][0], " ".join(el[0][2][:3]), "|", " ".join(el[0][3][:3]), flush=True)
print("best %.2f" % best[0], " ".join("%.4f" % x for x in best[1]))
print(" ".join(best[2]))
print(" ".join(best[3]))
