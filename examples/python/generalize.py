#!/usr/bin/env python3
"""How an evolved controller copes with other bodies (the paper's Fig. 6): replay one genome, harness
off, on bodies whose height percentile sweeps 5..95 (weight and breadth held at a percentile).

    python3 examples/python/generalize.py CHAMPION.json [--sex female] [--step 5] [--hold 50] [--out fig6.png]

Prints one line per body (height, distance, duration, how it ended) and, with --out, plots the
distance against height beside the distance on the body the genome evolved for."""
import argparse

import neatbiped as nb


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("genome")
    ap.add_argument("--sex", choices=("female", "male"), default=None,
                    help="default: the sex of the champion's own morphology, else female")
    ap.add_argument("--step", type=float, default=5.0, help="height percentile step")
    ap.add_argument("--hold", type=float, default=50.0, help="weight and breadth percentile")
    ap.add_argument("--out", default=None, help="PNG of distance against height")
    a = ap.parse_args()
    champ = nb.load_champion(a.genome)       # the champion's own trial settings and body
    genome, own = champ.genome, champ.morph
    tcfg = champ.trial if champ.trial is not None else nb.TrialConfig()
    morph = own.name if own is not None else None
    sex = a.sex or ("male" if morph and morph.startswith("male") else "female")
    rows = []
    p = 5.0
    while p <= 95.0 + 1e-9:
        m = nb.Morphology.from_percentiles(nb.MALE if sex == "male" else nb.FEMALE, p, a.hold, a.hold)
        r = nb.run_trial(genome, m, tcfg, harness=0.0)
        rows.append((p, m.height_m, r.distance_m, r.duration_s, r.termination_str))
        print("height p%-5g %.3f m: walked %6.2f m in %5.2f s (%s)" % rows[-1])
        p += a.step
    if own is not None:
        r = nb.run_trial(genome, own, tcfg, harness=0.0)
        print("own body %s (%.3f m): walked %.2f m in %.2f s (%s)" % (own.name, own.height_m, r.distance_m,
                                                                     r.duration_s, r.termination_str))
    if a.out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot([x[1] for x in rows], [x[2] for x in rows], "o-", label="other bodies")
        if own is not None:
            ax.axhline(r.distance_m, ls="--", color="grey", label="own body (%s)" % own.name)
        ax.set_xlabel("height (m)")
        ax.set_ylabel("distance without harness (m)")
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.out, dpi=90)
        print("wrote", a.out)


if __name__ == "__main__":
    main()
