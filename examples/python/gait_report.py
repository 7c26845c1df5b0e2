#!/usr/bin/env python3
"""What a gait is made of: the figures behind data/champions/README.md, from a replay's CSV.

    build/bin/replay CHAMPION.json --csv walk.csv
    python3 examples/python/gait_report.py walk.csv [--json]

Everything is sampled at the control ticks (replay writes one row per 0.07 s tick, contacts 0/1):
- waist height range and lateral range of the CoM;
- per foot: the highest lift above its starting height, the share of ticks it is off the ground,
  its forward travel, and how much of that travel happened between two ticks at which the foot was
  on the ground (sliding, rocking on heel or toe, or a lift too brief for the ticks to see);
- per controlled joint target (the ankles' too, for a controller with trial.ankle_outputs): how often it reverses direction by more than 0.3 (of its [0, 1]
  range) from one tick to the next (a period-2 "bang-bang" oscillation reverses at every tick);
- the knee and hip sagittal angle ranges (rad).
Needs nothing but the standard library."""
import argparse
import csv
import json

TARGETS = ("spine_transverse", "hip_r_coronal", "hip_r_sagittal", "knee_r", "hip_l_coronal", "hip_l_sagittal",
           "knee_l")
ANKLE_TARGETS = ("ankle_r_sagittal", "ankle_r_coronal", "ankle_l_sagittal", "ankle_l_coronal")   # trial.ankle_outputs
ANGLES = ("hip_r_sagittal", "knee_r", "hip_l_sagittal", "knee_l")


def report(rows):
    f = lambda r, k: float(r[k])
    out = {"ticks": len(rows) - 1, "seconds": f(rows[-1], "time_s")}
    out["waist_z_m"] = [min(f(r, "waist_z") for r in rows[1:]), max(f(r, "waist_z") for r in rows[1:])]
    out["com_y_m"] = [min(f(r, "com_y") for r in rows), max(f(r, "com_y") for r in rows)]
    feet = {}
    for s in "rl":
        z0 = f(rows[0], "foot_%s_z" % s)
        travel = grounded = 0.0
        for p, q in zip(rows, rows[1:]):
            dx = f(q, "foot_%s_x" % s) - f(p, "foot_%s_x" % s)
            travel += dx
            if p["contact_" + s] == "1" and q["contact_" + s] == "1":
                grounded += dx
        feet[s] = {
            "max_lift_m": max(f(r, "foot_%s_z" % s) - z0 for r in rows),
            "air_fraction": sum(1 for r in rows[1:] if r["contact_" + s] == "0") / (len(rows) - 1),
            "travel_m": travel,
            "travel_on_ground_m": grounded,
        }
    out["feet"] = feet
    rev = {}
    for k in TARGETS + tuple(a for a in ANKLE_TARGETS if "target_" + a in rows[0]):   # the ankles' when controlled
        v = [f(r, "target_" + k) for r in rows[1:]]
        rev[k] = sum(1 for a, b, c in zip(v, v[1:], v[2:]) if (b - a) * (c - b) < 0 and abs(b - a) > 0.3)
    out["target_reversals"] = rev
    out["target_ticks"] = len(rows) - 3
    out["angle_range_rad"] = {k: [min(f(r, "angle_" + k) for r in rows), max(f(r, "angle_" + k) for r in rows)]
                              for k in ANGLES}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", help="a replay --csv file")
    ap.add_argument("--json", action="store_true", help="one JSON object instead of text")
    a = ap.parse_args()
    with open(a.csv) as fh:
        rows = list(csv.DictReader(fh))
    if len(rows) < 4:
        raise SystemExit("%s: too few ticks for a gait (%d rows)" % (a.csv, len(rows)))
    r = report(rows)
    if a.json:
        print(json.dumps(r))
        return
    print("%d ticks, %.2f s; waist height %.3f-%.3f m; CoM lateral %.2f to %.2f m" % (
        r["ticks"], r["seconds"], r["waist_z_m"][0], r["waist_z_m"][1], r["com_y_m"][0], r["com_y_m"][1]))
    for s, name in (("r", "right"), ("l", "left")):
        ft = r["feet"][s]
        print("%-5s foot: lifts at most %.3f m, off the ground at %2.0f %% of ticks, travels %.2f m, %.2f m of it "
              "between two ticks on the ground" % (name, ft["max_lift_m"], 100 * ft["air_fraction"], ft["travel_m"],
                                                   ft["travel_on_ground_m"]))
    print("target reversals > 0.3 from tick to tick (of %d): %s" % (
        r["target_ticks"], ", ".join("%s %d" % kv for kv in r["target_reversals"].items())))
    print("angle ranges (rad): %s" % ", ".join("%s %.2f..%.2f" % (k, v[0], v[1])
                                               for k, v in r["angle_range_rad"].items()))


if __name__ == "__main__":
    main()
