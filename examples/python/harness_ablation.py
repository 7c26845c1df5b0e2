#!/usr/bin/env python3
"""Which part of the harness does a gait lean on? Replays one genome at a fixed harness strength with
each part of the support taken away in turn (issue 13).

    harness_ablation.py GENOME.json --harness 0.46        # a best_gen.json / champion.json of a run

The trial is the file's recorded one (body, physics, filter, clock, harness constants); each row
changes one field of its biped settings: the lateral spring-damper (harness_lateral 0), the
torsional springs (harness_torsional 0), the vertical partial weight support (harness_weight_support
0), the forward tow (harness_forward 0), the springs only (harness_restoring 0: the dampers stay),
and finally no harness at all. A gait that needs a part falls within seconds without it.

Measured (session 7, data/runs/README.md): run n1's generation-54 best (no tow) at h_s 0.46 walks
12.3 m in 15 s; without the lateral support it falls at 4.2 s, without the torsional at 1.9 s,
without the vertical at 1.8 s: it leans on every part, which is why the runs collapse as they fade.
"""
import argparse

import neatbiped as nb


VARIANTS = [
    ("as recorded", None, None),
    ("no lateral support", "harness_lateral", 0.0),
    ("no torsional support", "harness_torsional", 0.0),
    ("no vertical support", "harness_weight_support", 0.0),
    ("no forward tow", "harness_forward", 0.0),
    ("dampers only (no springs)", "harness_restoring", 0.0),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("genome")
    ap.add_argument("--harness", type=float, required=True, help="harness strength h_s in [0, 1]")
    a = ap.parse_args()
    champ = nb.load_champion(a.genome)
    tcfg = champ.trial if champ.trial is not None else nb.TrialConfig()
    morph = champ.morph if champ.morph is not None else nb.Morphology.from_name("female-p50")
    print("%s on %s at h_s %.3g:" % (a.genome, morph.name, a.harness))
    rows = [(name, field, value, a.harness) for name, field, value in VARIANTS] + [("no harness", None, None, 0.0)]
    for name, field, value, hs in rows:
        saved = getattr(tcfg.biped, field) if field else None
        if field:
            b = tcfg.biped
            setattr(b, field, value)
            tcfg.biped = b
        r = nb.run_trial(champ.genome, morph, tcfg, harness=hs)
        print("  %-28s %6.2f m in %5.2f s (%s)" % (name, r.distance_m, r.duration_s, r.termination_str))
        if field:
            b = tcfg.biped
            setattr(b, field, saved)
            tcfg.biped = b


if __name__ == "__main__":
    main()
