#!/usr/bin/env python3
"""How a walker fares under motor or sensor noise it may not have been evolved with (trial.output_noise, sensor_noise).

    python3 examples/python/noise_robustness.py CHAMPION.json [--noise 0 0.005 0.01 0.02] [--kind motor|sensor]
                                                [--seeds 20] [--seconds 60] [--first-seed 1001] [--json]

For each noise level (--kind motor, the default: sd in the [0, 1] output units, added to every target the trial
sends each tick; sensor: sd in the network inputs' units, added to every sensor but the contacts) the
champion walks --seeds trials of --seconds with the harness off on its own body and trial settings, trial i
with push_seed first-seed + i (the seed of its noise, and of its pushes if it has any), and the report gives
the share that stayed up the whole trial, the quartiles of the time upright and the median distance. A gait
that depends on one exact trajectory falls within seconds under 0.01; data/runs/noise-s16 has the figures
of the scripted and evolved walkers. The same as `replay CHAMPION --seconds S --output-noise SD --push-seed N`
once per trial (--sensor-noise for --kind sensor), in one process.
"""
import argparse
import json
import statistics

import neatbiped as nb


def quartiles(v):
    v = sorted(v)
    q = lambda p: v[min(len(v) - 1, int(p * len(v)))]
    return q(0.25), statistics.median(v), q(0.75)


def robustness(path, levels, seeds, seconds, first_seed, kind="motor"):
    doc = nb.ChampionDocument.load(path)
    g, tc = doc.genome(), doc.trial()
    morph = nb.Morphology.from_name(doc.morph_name())
    tc.duration_s, tc.unassisted_duration_s = seconds, 0.0
    tc.push_trials = 1   # one trial per seed: the result is that trial's
    out = []
    for sd in levels:
        if kind == "sensor":
            tc.sensor_noise = sd
        else:
            tc.output_noise = sd
        up, dist = [], []
        for i in range(seeds):
            tc.push_seed = first_seed + i
            r = nb.run_trial(g, morph, tc, 0.0)
            up.append(r.duration_s)
            dist.append(r.distance_m)
        q1, med, q3 = quartiles(up)
        out.append({"noise": sd, "trials": seeds, "whole": sum(t >= seconds - 1e-6 for t in up),
                    "upright_s": [q1, med, q3], "distance_m": statistics.median(dist)})
    return {"champion": path, "morph": doc.morph_name(), "kind": kind, "seconds": seconds, "first_seed": first_seed,
            "levels": out}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("champion")
    ap.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.005, 0.01, 0.02])
    ap.add_argument("--kind", choices=("motor", "sensor"), default="motor")
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--first-seed", type=int, default=1001)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if a.seeds < 1 or a.seconds <= 0 or a.first_seed < 0 or a.first_seed + a.seeds - 1 > 2147483647:
        ap.error("--seeds must be >= 1, --seconds > 0, and the seeds within [0, 2147483647]")
    for sd in a.noise:
        if not 0.0 <= sd <= 0.2:
            ap.error("--noise %g: each level must be within [0, 0.2] (trial.output_noise, sensor_noise)" % sd)
    rep = robustness(a.champion, a.noise, a.seeds, a.seconds, a.first_seed, a.kind)
    if a.json:
        print(json.dumps(rep, indent=1))
        return
    print("%s on %s, %g s trials, harness off, %s noise, seeds %d-%d:" % (a.champion, rep["morph"], a.seconds, a.kind,
                                                                          a.first_seed, a.first_seed + a.seeds - 1))
    for lv in rep["levels"]:
        q1, med, q3 = lv["upright_s"]
        print("  noise %.3f: up the whole trial %d of %d; upright median %.1f s (quartiles %.1f-%.1f); distance median %.2f m"
              % (lv["noise"], lv["whole"], lv["trials"], med, q1, q3, lv["distance_m"]))


if __name__ == "__main__":
    main()
