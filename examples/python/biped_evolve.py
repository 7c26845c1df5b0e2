#!/usr/bin/env python3
"""Evolve and replay the biped (short: a small population, a few generations).

    python3 examples/python/biped_evolve.py [--pop 32] [--gens 6] [--seconds 4] [--threads 2]
                                            [--morph female-p50] [--out champion.json]

The fitness is the library's trial (distance walked by the hindmost foot) with the support
harness fading over the generations, as in the paper; trials run in a thread pool (the GIL is
released during each trial). The champion is saved and replayed without the harness; compare
with `build/bin/replay champion.json --morph female-p50`."""
import argparse

import neatbiped as nb


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pop", type=int, default=32)
    ap.add_argument("--gens", type=int, default=6)
    ap.add_argument("--seconds", type=float, default=4.0, help="trial length during evolution")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--morph", default="female-p50")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="champion.json")
    a = ap.parse_args()

    cfg = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS)
    cfg.pop_size = a.pop
    morph = nb.Morphology.from_name(a.morph)
    tc = nb.TrialConfig()
    tc.duration_s = a.seconds
    harness_gens = max(1, a.gens - 1)  # fade the harness out over the run

    pop = nb.Population(cfg, a.seed)
    for gen in range(a.gens):
        hs = nb.harness_strength(gen, harness_gens)
        pop.evaluate(lambda g: nb.run_trial(g, morph, tc, hs).fitness, workers=a.threads)
        if gen > 0 and hs != nb.harness_strength(gen - 1, harness_gens):
            pop.reset_stagnation()  # a new fitness function: old records must not count as stagnation
        pop.advance()
        s = pop.stats()
        print("gen %2d  harness %.2f  best %.3f m  mean %.3f m  species %d  nodes %.1f" % (
            s.generation, hs, s.best_fitness, s.mean_fitness, s.num_species, s.mean_nodes))

    champion, fit = pop.best()
    champion.save(a.out)
    print("champion (fitness %.3f during evolution) saved to %s" % (fit, a.out))

    # replay: a fresh full-length trial without the harness, tick by tick
    trial = nb.Trial(champion, morph, nb.TrialConfig(), 0.0)
    biped = trial.biped
    while not trial.tick():
        pass
    r = trial.result
    pos, _ = biped.segment_pose(nb.NB_SEG_WAIST)
    print("replay on %s: walked %.2f m in %.2f s, ended: %s (waist at x = %.2f m)" % (
        a.morph, r.distance_m, r.duration_s, r.termination_str, pos[0]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
