"""dagger.py (session 16) with session 17's additions (issue 13; a measurement, not part of the library).
usage: [ENV] python dg_gated.py CHAMPION GAINS_NAME ITER OUTPREFIX [HIDDEN]
As dagger.py: DAgger (Ross, Gordon & Bagnell 2011) from walk.c's ANK=2 scripted walker (gains GAINS_NAME of
../scripted-s13/gains.txt, ported) into the side networks' function class, iteration 0 fitting the expert's own
rollout, later ones the states the network reaches. Each network is rolled out here (30 s or a fall, the trial's
fall rules) and its weights saved (OUTPREFIX_iN.npy). Environment:
  SPG=1     the expert's spine yaw term changes sign with the stance leg (walk.c SPG=1, session 18)
  OBS=1     the expert's stance leg and time into it from the library's clock with phase resetting (walk.c OBS=1)
  GATED=i,j the learner's inputs get copies of inputs i, j, ... (columns of its 18: 0 bias, 1 side, 2-12 the 11
            inputs, 13-14 the clock's sin and cos, 15-17 roll, pitch, yaw) times a gate: the own foot's contact, or
  PGATE=1   the clock's half (+1 while its own leg is in stance by the clock, -1 otherwise), the gate itself too
  NOISE=sd  the network's rollouts under the library's output noise (after the filter, clipped; NSEED, default 1)
  ADAM=n    HIDDEN 0: the least-squares fit refined by n steps of Adam on the cross-entropy of the [0, 1] targets
  EVAL=W.npy  no fitting: NSEEDS (default 10) rollouts of SECONDS (default 60) with those weights, noise seeds
            1001 + k, one line each"""
import sys, json, math
import numpy as np
import os as _os
GATED = [int(i) for i in _os.environ.get('GATED', '').split(',') if i.strip()]
PGATE = int(_os.environ.get('PGATE', '0')); SPG = int(_os.environ.get('SPG', '0')); ADAM = int(_os.environ.get('ADAM', '0')); OBS = int(_os.environ.get('OBS', '0'))
import neatbiped as nb
champ, gname, iters, outp = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
P = None
import os
for l in open('/work/main/data/runs/scripted-s13/gains.txt'):
    if l.startswith(gname + ':'): P = [float(x) for x in l.split(':')[1].split()]
P += [0.0] * (21 - len(P))
thf, cd, cv, the, ed, ev, ksw, tmax, cl, cdl, cvl, kyaw, kpitch, vstar, krs, krw, ka1, ka2, kc1, kc2, kps = P
D = json.load(open(champ)); G0 = D['genome']
doc = nb.ChampionDocument.load(champ); tc = doc.trial(); morph = nb.Morphology.from_name(D['provenance']['morph'])
tc.push_trials = 1; tc.push_dv_mps = 0; tc.push_reseed = 0; tc.duration_s = 30; tc.unassisted_duration_s = 30
sc = nb.ControllerScales.for_morph(morph)
DOF = {n: i for i, n in enumerate(nb.DOF_NAMES)}
HS, HC, KN = [DOF['hip_r_sagittal'], DOF['hip_l_sagittal']], [DOF['hip_r_coronal'], DOF['hip_l_coronal']], [DOF['knee_r'], DOF['knee_l']]
AS, AC, SP = [DOF['ankle_r_sagittal'], DOF['ankle_l_sagittal']], [DOF['ankle_r_coronal'], DOF['ankle_l_coronal']], DOF['spine_transverse']
C7 = [SP, HC[0], HS[0], KN[0], HC[1], HS[1], KN[1]]
CP = tc.control_period_s; F = tc.clock_hz * CP
class Expert:
    def __init__(s, spec, aor): s.st, s.tau, s.prevc = 0, 0.0, [1, 1]; s.r = list(spec.dof_range_flat()); s.aor = aor
    def rng(s, d): return s.r[2 * d], s.r[2 * d + 1]
    def cl(s, x, d): lo, hi = s.rng(d); return min(max(x, lo), hi)
    def u(s, x, d): lo, hi = s.rng(d); return min(max(0.1 + 0.8 * (x - lo) / (hi - lo), 0.1), 0.9)
    def act(s, sen, ct, phi=None):
        sw = 1 - s.st
        if OBS: s.st, s.tau = (0 if phi < 0.5 else 1), math.fmod(phi, 0.5) / tc.clock_hz   # walk.c OBS=1: the clock's stance
        elif (s.tau > 0.2 and ct[sw] and not s.prevc[sw]) or s.tau > tmax: s.st, s.tau = sw, 0.0
        s.prevc = list(ct); st = s.st; w = 1 - st
        fo = [[sen[9], sen[10]], [sen[11], sen[12]]]
        d, vx, dl, vl = -fo[st][0], sen[14], -fo[st][1], sen[15]
        roll, pitch, yaw = sen[16], sen[17], sen[18]
        out = {}
        out[HS[w]] = s.cl(thf + cd * d + cv * (vx - vstar) + kpitch * pitch, HS[w])
        out[HS[st]] = s.cl(-the + ed * d + ev * (vx - vstar) + kps * pitch, HS[st])
        out[KN[w]] = 1.5 if s.tau < ksw else 0.0
        out[KN[st]] = 0.0
        sg = -1 if w == 0 else 1
        out[HC[w]] = s.cl(cl + sg * (cdl * dl + cvl * vl) + krw * sg * roll, HC[w])
        out[HC[st]] = s.cl(krs * (-1 if st == 0 else 1) * roll, HC[st])
        out[SP] = s.cl(kyaw * yaw * (-1 if SPG and st == 1 else 1), SP)   # SPG=1: walk.c SPG=1
        off = [0.0] * 4
        off[2 * st] = ka1 * d + ka2 * (vx - vstar)
        off[2 * st + 1] = (-1 if st == 0 else 1) * (kc1 * dl + kc2 * vl)
        ua = []
        for k in range(4):
            dd = AC[k // 2] if k & 1 else AS[k // 2]
            lo, hi = s.rng(dd); h = 0.5 * (hi - lo) * s.aor
            ua.append(min(max(0.5 + 0.4 * off[k] / h, 0.1), 0.9))
        s.tau += CP
        u7 = [s.u(out[d], d) for d in C7]
        return u7, ua
class Clock:
    def __init__(s): s.prev, s.tick, s.off = [-1.0, -1.0], 0.0, 0.0
    def phase(s, c):
        if c[0] < 0 and s.prev[0] > 0: s.tick, s.off = 0.0, 0.0
        elif c[1] < 0 and s.prev[1] > 0: s.tick, s.off = 0.0, 0.5
        s.prev = [c[0], c[1]]; s.cyc = math.fmod(s.off + s.tick * F, 1.0); phi = 2 * math.pi * s.cyc; s.tick += 1
        return math.sin(phi), math.cos(phi)
def rows_of(sen, sn, cs, u7, ua, cyc=0.0):
    X, Y = [], []   # X rows: this tick's 18 network inputs (biases first)
    for side in (0, 1):
        sg = 1 if side == 0 else -1
        x = [1.0, float(sg)] + list(nb.controller_inputs(sc, sen, side)) + [sg * sn, sg * cs, sg * sen[16], sen[17], sg * sen[18]]
        if GATED:   # the own contact (+1 / -1) times every continuous input: a linear network's stance/swing gains
            c = x[11]
            if PGATE: c = 1.0 if (cyc < 0.5) == (side == 0) else -1.0   # PGATE=1: the clock's half instead (+1: own stance)
            x = x + [c * x[i] for i in GATED] + ([c] if PGATE else [])
        X.append(x)
        Y.append([u7[1], u7[2], u7[3], u7[0], ua[0], ua[1]] if side == 0 else [u7[4], u7[5], u7[6], u7[0], ua[2], ua[3]])
    return X, Y
def rollout(net_W):
    b = nb.Biped(morph, tc.biped); spec = b.body_spec(); ex = Expert(spec, tc.biped.ankle_offset_range); clk = Clock()
    per = int(round(CP / b.dt))
    alpha = 1 - math.exp(-CP / tc.output_tau_s)
    y7 = None; ya = [0.5] * 4; X, Y, XP = [], [], []; hid = [None, None]; prevx = [None, None]
    x0 = b.com[0][0]
    while b.time < tc.duration_s:
        sen = list(b.sensors); ct = b.contacts
        sn, cs = clk.phase(sen[7:9])
        u7, ua = ex.act(sen, ct, clk.cyc)
        xs, ys = rows_of(sen, sn, cs, u7, ua, clk.cyc); X += xs; Y += ys
        XP += [prevx[k] if prevx[k] is not None else xs[k] for k in (0, 1)]   # the hidden layer's inputs: last tick's
        if net_W is None: a7, aa = u7, ua
        else:
            o = [predict(net_W, np.array([xs[k]]), np.array([XP[-2 + k]]), first=prevx[k] is None)[0] for k in (0, 1)]
            a7 = [0.5 * (o[0][3] + o[1][3]), o[0][0], o[0][1], o[0][2], o[1][0], o[1][1], o[1][2]]
            aa = [o[0][4], o[0][5], o[1][4], o[1][5]]
        if y7 is None: y7 = list(b.dof_targets); y7 = [ex.u(y7[d], d) for d in C7]
        y7 = [y + alpha * (a - y) for y, a in zip(y7, a7)]; ya = [y + alpha * (a - y) for y, a in zip(ya, aa)]
        prevx = xs
        if net_W is not None and NOISE > 0:   # the library's output_noise: after the filter, clipped
            b.set_targets([min(max(v + NRS.normal(0, NOISE), 0), 1) for v in y7]); b.set_ankle_targets([min(max(v + NRS.normal(0, NOISE), 0), 1) for v in ya])
        else:
            b.set_targets(y7); b.set_ankle_targets(ya)
        b.step(per)
        wz = b.segment_pose(SEG_WAIST)[0][2]
        if wz < tc.fall_fraction * Z0[0] or (b.ground_mask & ~FEET): break
    return X, XP, Y, b.time, b.com[0][0] - x0
SEG = {n: i for i, n in enumerate(nb.SEGMENT_NAMES)} if hasattr(nb, 'SEGMENT_NAMES') else None
SEG_WAIST = SEG['waist']; FEET = (1 << SEG['foot_r']) | (1 << SEG['foot_l'])
Z0 = [nb.Biped(morph, tc.biped).segment_pose(SEG_WAIST)[0][2]]
H = int(sys.argv[5]) if len(sys.argv) > 5 else 0
NOISE = float(os.environ.get('NOISE', '0')); NRS = np.random.RandomState(int(os.environ.get('NSEED', '1')))
def sig(z): return 1 / (1 + np.exp(-z))
def predict(W, X, XP, first=False):
    if H == 0: return sig(X @ W)
    V, Wd, U = W
    h = np.zeros((len(X), H)) if first else sig(XP @ V)   # hidden activations start at 0 (a fresh state)
    return sig(X @ Wd + h @ U)
def fit(X, XP, Y, ridge=1e-3):
    X = np.array(X); XP = np.array(XP); Y = np.clip(np.array(Y), 0.03, 0.97); L = np.log(Y / (1 - Y))
    Wd = np.linalg.solve(X.T @ X + ridge * len(X) * np.eye(X.shape[1]), X.T @ L)
    if H == 0 and ADAM:   # ADAM=1: then the cross-entropy of the [0, 1] targets by Adam, from the least squares
        m1 = np.zeros_like(Wd); m2 = np.zeros_like(Wd); Yr = np.array(Y)
        for t in range(1, ADAM + 1):
            g = X.T @ (sig(X @ Wd) - Yr) / len(X) + 1e-5 * Wd
            m1 = 0.9 * m1 + 0.1 * g; m2 = 0.999 * m2 + 0.001 * g ** 2
            Wd -= 0.02 * (m1 / (1 - 0.9 ** t)) / (np.sqrt(m2 / (1 - 0.999 ** t)) + 1e-8); np.clip(Wd, -8, 8, out=Wd)
    if H == 0: return Wd, np.sqrt(((sig(X @ Wd) - Y) ** 2).mean(0))
    rs = np.random.RandomState(0)
    V = rs.normal(0, 0.5, (X.shape[1], H)); U = rs.normal(0, 0.1, (H, Y.shape[1]))
    ps = [V, Wd, U]; m1 = [np.zeros_like(p) for p in ps]; m2 = [np.zeros_like(p) for p in ps]
    for t in range(1, 3001):   # Adam on the cross-entropy of the [0, 1] targets
        h = sig(XP @ V); o = sig(X @ Wd + h @ U); g = (o - Y) / len(X)
        gU = h.T @ g; gWd = X.T @ g; gh = (g @ U.T) * h * (1 - h); gV = XP.T @ gh
        gs = [gV + 1e-4 * V, gWd + 1e-4 * Wd, gU + 1e-4 * U]
        for k in range(3):
            m1[k] = 0.9 * m1[k] + 0.1 * gs[k]; m2[k] = 0.999 * m2[k] + 0.001 * gs[k] ** 2
            ps[k] -= 0.01 * (m1[k] / (1 - 0.9 ** t)) / (np.sqrt(m2[k] / (1 - 0.999 ** t)) + 1e-8)
            np.clip(ps[k], -8, 8, out=ps[k])
        V, Wd, U = ps
    return (V, Wd, U), np.sqrt(((predict((V, Wd, U), X, XP) - Y) ** 2).mean(0))
def genome(W):
    G = json.loads(json.dumps(G0))
    ins = [n['marker'] for n in G['nodes'] if n['kind'] in ('bias', 'input')]
    outs = [n['marker'] for n in G['nodes'] if n['kind'] == 'output']
    G['nodes'] = [n for n in G['nodes'] if n['kind'] != 'hidden']
    mk = max(c['marker'] for c in G['conns']) + 1; nm = max(n['marker'] for n in G0['nodes']) + 1; conns = []
    Wd = W if H == 0 else W[1]
    def add(a, b, w):
        nonlocal mk
        conns.append({'marker': mk, 'from': a, 'to': b, 'weight': float(max(-8, min(8, w))), 'born': 0}); mk += 1
    for i, a in enumerate(ins):
        for o, b in enumerate(outs): add(a, b, Wd[i, o])
    if H:
        V, _, U = W
        for j in range(H):
            G['nodes'].append({'marker': nm + j, 'kind': 'hidden', 'born': 0})
            for i, a in enumerate(ins): add(a, nm + j, V[i, j])
            for o, b in enumerate(outs): add(nm + j, b, U[j, o])
    G['conns'] = conns; return G
XA, XPA, YA = [], [], []
W = None
if _os.environ.get('EVAL'):   # EVAL=weights.npy: N noise seeds (NSEEDS, from 1001) of SECONDS (default 60) with those weights
    W = np.load(_os.environ['EVAL'], allow_pickle=True); tc.duration_s = float(_os.environ.get('SECONDS', '60'))
    for k in range(int(_os.environ.get('NSEEDS', '10'))):
        NRS = np.random.RandomState(1001 + k)
        _, _, _, T, dx = rollout(W)
        print('seed %d: %.2f s %.2f m' % (1001 + k, T, dx), flush=True)
    sys.exit(0)
for it in range(iters):
    X, XP, Y, T, dx = rollout(W)
    XA += X; XPA += XP; YA += Y
    W, err = fit(XA, XPA, YA)
    _, _, _, T2, dx2 = rollout(W)
    print('iter %d: rollout %s %.2f s %.2f m; rows %d; fit rms %s; network: %.2f m in %.2f s' % (
        it, 'expert' if it == 0 else 'network', T, dx, len(XA), ' '.join('%.3f' % e for e in err), dx2, T2), flush=True)
    np.save('%s_i%d.npy' % (outp, it), W if H == 0 else np.array(W, dtype=object), allow_pickle=True)
