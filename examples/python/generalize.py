#!/usr/bin/env python3
"""How an evolved controller copes with other bodies (the paper's Fig. 6): replay one genome, harness
off, on bodies whose height percentile sweeps 5..95 (weight and breadth held at a percentile).

    python3 examples/python/generalize.py CHAMPION.json [--sex female] [--step 5] [--hold 50] [--trials N]
                                          [--out fig6.png]

Prints one line per body (height, distance, duration, how it ended) and, with --out, plots the
distance against height beside the distance on the body the genome evolved for. A champion whose
trial has noise or pushes walks one draw of them per body unless --trials N is given: then each body
(and the own) walks N trials, the i-th with the noise and pushes of the trial's push_seed + i, and
the distance is their mean (one noisy trial per body is a lottery for a gait that falls now and then:
a stature a millimetre away can fall where this one walks; tests/test_champions.c uses 8)."""
import argparse

import neatbiped as nb


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("genome")
    ap.add_argument("--sex", choices=("female", "male"), default=None,
                    help="default: the sex of the champion's own morphology, else female")
    ap.add_argument("--step", type=float, default=5.0, help="height percentile step")
    ap.add_argument("--hold", type=float, default=50.0, help="weight and breadth percentile")
    ap.add_argument("--trials", type=int, default=1, help="noise draws per body (mean distance); default 1")
    ap.add_argument("--out", default=None, help="PNG of distance against height")
    a = ap.parse_args()
    champ = nb.load_champion(a.genome)       # the champion's own trial settings and body
    genome, own = champ.genome, champ.morph
    tcfg = champ.trial if champ.trial is not None else nb.TrialConfig()
    morph = own.name if own is not None else None
    sex = a.sex or ("male" if morph and morph.startswith("male") else "female")
    if a.trials < 1:
        ap.error("--trials must be at least 1")

    def walk(m):
        """(mean distance, the first trial's result) over a.trials draws of the trial's noise"""
        if a.trials == 1:
            r0 = nb.run_trial(genome, m, tcfg, harness=0.0)
            return r0.distance_m, r0
        one = tcfg.copy()
        one.push_trials = 1
        one.bodies = 1   # this body alone
        ds, first = [], None
        for i in range(a.trials):
            one.push_seed = (tcfg.push_seed + i) % 2147483648   # as the library numbers a trial's draws
            ri = nb.run_trial(genome, m, one, harness=0.0)
            first = first or ri
            ds.append(ri.distance_m)
        return sum(ds) / len(ds), first

    rows = []
    p = 5.0
    while p <= 95.0 + 1e-9:
        m = nb.Morphology.from_percentiles(nb.MALE if sex == "male" else nb.FEMALE, p, a.hold, a.hold)
        d, r = walk(m)
        rows.append((p, m.height_m, d, r.duration_s, r.termination_str))
        print(("height p%-5g %.3f m: walked %6.2f m in %5.2f s (%s)" if a.trials == 1 else
               "height p%-5g %.3f m: walked %6.2f m (mean of " + str(a.trials) + "; the first up %.2f s, %s)") % rows[-1])
        p += a.step
    if own is not None:
        d_own, r = walk(own)
        print("own body %s (%.3f m): walked %.2f m%s (the first trial up %.2f s, %s)" % (
            own.name, own.height_m, d_own, "" if a.trials == 1 else " (mean of %d)" % a.trials, r.duration_s,
            r.termination_str))
    if a.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot([x[1] for x in rows], [x[2] for x in rows], "o-", label="other bodies")
        if own is not None:
            ax.axhline(d_own, ls="--", color="grey", label="own body (%s)" % own.name)
        ax.set_xlabel("height (m)")
        ax.set_ylabel("distance without harness (m)" if a.trials == 1 else
                      "distance without harness, mean of %d noise draws (m)" % a.trials)
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.out, dpi=90)
        try:   # a palette: a quarter of the bytes (the pictures under data/ count towards its 8 MB)
            from PIL import Image
            Image.open(a.out).convert("RGB").quantize(colors=48, method=Image.Quantize.MEDIANCUT).save(a.out, optimize=True)
        except ImportError:
            pass
        print("wrote", a.out)


if __name__ == "__main__":
    main()
