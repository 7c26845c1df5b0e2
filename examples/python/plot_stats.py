#!/usr/bin/env python3
"""Plot an evolve run's progress from its stats.csv (one row per generation).

    python3 examples/python/plot_stats.py runs/female-p50-s1 [--out progress.png]

Four panels over the generations: best and mean fitness (under that generation's harness) with
the harness strength; the distance walked WITHOUT the harness by each generation's best, and the
champion so far; the species count and the steered compatibility threshold; mean genome size."""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(folder):
    path = os.path.join(folder, "stats.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise SystemExit("plot_stats: cannot read %s: %s (give an evolve output folder)" % (path, e.strerror))
    if not rows:
        raise SystemExit("%s/stats.csv has no generations yet" % folder)
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", help="an evolve output folder (holding stats.csv)")
    ap.add_argument("--out", default=None, help="PNG to write (default: FOLDER/progress.png)")
    a = ap.parse_args()
    s = read(a.folder)
    g = s["generation"]
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    ax[0].plot(g, s["best_fitness"], label="best fitness")
    ax[0].plot(g, s["mean_fitness"], label="mean fitness")
    ax[0].set_ylabel("fitness (m)")
    h = ax[0].twinx()
    h.plot(g, s["harness"], "k:", label="harness h_s")
    h.set_ylabel("harness h_s")
    h.set_ylim(0, 1.05)
    ax[0].legend(loc="upper right")
    ax[1].plot(g, s["best_unassisted_m"], ".", ms=3, label="generation best, harness off")
    ax[1].plot(g, s["champion_m"], label="champion so far")
    ax[1].axhline(2.0, color="grey", lw=0.8, ls="--")
    ax[1].set_ylabel("distance without harness (m)")
    ax[1].legend(loc="upper left")
    ax[2].plot(g, s["species"], label="species")
    ax[2].set_ylabel("species")
    t = ax[2].twinx()
    t.plot(g, s["compat_threshold"], "k:", label="threshold")
    t.set_ylabel("compatibility threshold")
    ax[3].plot(g, s["mean_nodes"], label="neurons")
    ax[3].plot(g, s["mean_conns"], label="connections")
    ax[3].set_ylabel("mean genome size")
    ax[3].set_xlabel("generation")
    ax[3].legend(loc="upper left")
    fig.suptitle(os.path.basename(os.path.normpath(a.folder)))
    fig.tight_layout()
    out = a.out or os.path.join(a.folder, "progress.png")
    fig.savefig(out, dpi=90)
    print("wrote %s (%d generations; champion %.2f m)" % (out, len(g), s["champion_m"][-1]))


if __name__ == "__main__":
    main()
