#!/usr/bin/env python3
"""A champion's walk as pictures: a filmstrip of one stride (side and front views of the 8 segments as
boxes, at 8 instants) and the knee and hip sagittal angles over that stride beside a human reference.

    gait_pictures.py CHAMPION.json [--seconds 60] [--out PREFIX]   # PREFIX-gait.png (default: beside the file)

The trial is the champion's recorded one (load_champion: its morphology, physics and output filter),
harness off, for --seconds. The stride shown is the right foot's, strike to strike, taken from the
middle of the replay (the median stride by duration among those after the first 5 s). The gait
figures printed (and written on the picture) are neatbiped.Gait's (include/neatbiped/gait.h).

Human reference: approximate normative sagittal joint angles of level walking at natural cadence
(Winter, D. A., Biomechanics and Motor Control of Human Movement, 4th ed., Wiley 2009, the normative
gait data of its appendix), as rounded values every 5 % of the cycle from heel strike — the shape
and the peaks (knee ~18 deg in loading, ~60 deg in swing at ~72 %; hip ~30 deg flexed at strike,
~10 deg extended before toe-off), good to about +-5 deg: a guide for the eye, not data to fit.
"""
import argparse
import math
import os

import numpy as np

import neatbiped as nb

# % of the gait cycle from heel strike (0, 5, ..., 100), degrees (flexion positive)
WINTER_KNEE = [5, 12, 17, 19, 17, 13, 9, 6, 5, 6, 9, 16, 28, 43, 56, 61, 57, 44, 26, 10, 5]
WINTER_HIP = [30, 29, 27, 24, 20, 16, 12, 8, 4, 0, -4, -8, -6, 0, 9, 18, 25, 30, 32, 31, 30]


def box_corners(size, pos, quat):
    """The 8 corners (8 x 3) of a box of extents size centred at pos, rotated by quat (x, y, z, w)."""
    x, y, z, w = quat
    rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    half = np.asarray(size) / 2
    c = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    return c @ rot.T + np.asarray(pos)


def hull2d(points):
    """Convex hull of 2-D points (monotone chain), counter-clockwise."""
    pts = sorted(map(tuple, points))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def record(champ, seconds):
    """Per control tick: time, the 8 segments' (pos, quat), joint angles, contacts; and the Gait."""
    tc = champ.trial
    tc.duration_s = seconds
    tc.unassisted_duration_s = 0
    trial = nb.Trial(champ.genome, champ.morph, tc)
    body = trial.biped
    spec = body.body_spec()
    sizes = np.asarray(spec.seg_size).reshape(nb.NUM_SEGMENTS, 3)
    gait = nb.Gait(int(seconds / tc.control_period_s) + 3)
    frames = []

    def grab():
        poses = [body.segment_pose(s) for s in range(nb.NUM_SEGMENTS)]
        frames.append((body.time, poses, body.joint_angles.copy(), body.contacts))
        gait.add_trial(trial)
    grab()
    while not trial.tick():
        grab()
    grab()
    return frames, sizes, gait.metrics(), trial.result


def pick_stride(frames):
    """(start, end) tick indices of a right-foot stride in the middle of the replay, or None."""
    strikes, prev = [], 1
    for k, f in enumerate(frames):
        c = f[3][0]
        if c and not prev:
            strikes.append(k)
        prev = c
    strides = [(a, b) for a, b in zip(strikes, strikes[1:]) if frames[a][0] >= 5.0] or list(zip(strikes, strikes[1:]))
    if not strides:
        return None
    strides.sort(key=lambda s: frames[s[1]][0] - frames[s[0]][0])
    return strides[len(strides) // 2]


def small_png(path, colors=48):
    """Re-save a matplotlib PNG with a palette of `colors` (a quarter of the bytes; the pictures under data/ count
    towards its 8 MB). Left as it is when Pillow is missing."""
    try:
        from PIL import Image
    except ImportError:
        return
    Image.open(path).convert("RGB").quantize(colors=colors, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("champion")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--out", help="output prefix (default: the champion's path without .json)")
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    champ = nb.load_champion(a.champion)
    frames, sizes, gm, res = record(champ, a.seconds)
    stride = pick_stride(frames)
    name = os.path.basename(a.champion)[:-5]
    prefix = a.out or a.champion[:-5]
    fig = plt.figure(figsize=(13, 7.2), dpi=80)
    title = ("%s on %s: %.2f m in %.1f s (%s); cadence %s/min, knees %s rad, foot lift %s m, "
             "reversals <= %s, CoT %s") % (
        name, champ.morph.name, res.distance_m, res.duration_s, nb.termination_str(res.termination),
        gm["cadence_per_min"], gm["knee_peak_rad"], gm["foot_lift_m"], gm["reversal_rate_max"], gm["cost_of_transport"])
    fig.suptitle(title, fontsize=9)
    if stride is None:
        fig.text(0.5, 0.5, "no complete stride of the right foot in the replay", ha="center")
        fig.savefig(prefix + "-gait.png")
        print("no stride; wrote", prefix + "-gait.png")
        return
    k0, k1 = stride
    picks = np.linspace(k0, k1, 8).round().astype(int)
    colors = ["#555555", "#777777", "#c0392b", "#e74c3c", "#922b21", "#2471a3", "#5dade2", "#1a5276"]
    for row, (ax_i, ax_j, label) in enumerate(((0, 2, "side (forward, up)"), (1, 2, "front (left, up)"))):
        for col, k in enumerate(picks):
            ax = fig.add_axes([0.02 + col * 0.12, 0.585 - row * 0.29, 0.115, 0.27])
            t, poses, _, contacts = frames[k]
            # the views are in the body's own heading (the waist's yaw), about its centre
            wq = poses[nb.NB_SEG_WAIST][1]
            yaw = math.atan2(2 * (wq[3] * wq[2] + wq[0] * wq[1]), 1 - 2 * (wq[1] ** 2 + wq[2] ** 2))
            c, sn = math.cos(-yaw), math.sin(-yaw)
            centre = np.mean([p[0] for p in poses], axis=0)
            turn = np.array([[c, -sn, 0], [sn, c, 0], [0, 0, 1]])
            cx = 0.0
            for s in range(nb.NUM_SEGMENTS):
                pts = box_corners(sizes[s], poses[s][0], poses[s][1]) - [centre[0], centre[1], 0]
                pts = (pts @ turn.T)[:, [ax_i, ax_j]]
                ax.add_patch(Polygon(hull2d(pts), closed=True, fc=colors[s], ec="k", lw=0.5, alpha=0.85))
            ax.axhline(0, color="k", lw=0.8)
            ax.set_xlim(cx - 0.6, cx + 0.6)
            ax.set_ylim(-0.05, 1.9)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            foot = ("R" if contacts[0] else "") + ("L" if contacts[1] else "")
            ax.set_title("%.2f s %s" % (t - frames[k0][0], foot or "air"), fontsize=8)
            if col == 0:
                ax.set_ylabel(label, fontsize=8)
    ts = np.array([frames[k][0] for k in range(k0, k1 + 1)])
    cyc = 100 * (ts - ts[0]) / (ts[-1] - ts[0])
    knee = np.degrees([frames[k][2][nb.NB_DOF_KNEE_R] for k in range(k0, k1 + 1)])
    hip = np.degrees([frames[k][2][nb.NB_DOF_HIP_R_SAGITTAL] for k in range(k0, k1 + 1)])
    ref = np.arange(0, 101, 5)
    for i, (ours, winter, label) in enumerate(((knee, WINTER_KNEE, "knee flexion"), (hip, WINTER_HIP, "hip flexion"))):
        ax = fig.add_axes([0.07 + i * 0.48, 0.06, 0.42, 0.17])
        ax.plot(ref, winter, "k--", lw=1.2, label="human (approx., after Winter 2009)")
        ax.plot(cyc, ours, color="#c0392b", lw=1.6, label="%s, right leg (%.2f s stride)" % (name, ts[-1] - ts[0]))
        if i == 1:
            r = champ.trial.biped.hip_sagittal_range if champ.trial is not None else math.pi / 16
            lim = math.degrees(r)
            ax.axhspan(-lim, lim, color="#f5b7b1", alpha=0.3,
                       label="Table I hip range" if abs(r - math.pi / 16) < 1e-12 else "hip range (+-%.0f deg)" % lim)
        ax.set_xlim(0, 100)
        ax.set_xlabel("% of the stride from the right foot's strike", fontsize=8)
        ax.set_ylabel(label + ", deg", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=7, loc="upper left")
    fig.savefig(prefix + "-gait.png")
    small_png(prefix + "-gait.png")
    print("wrote %s-gait.png (stride %.2f-%.2f s)" % (prefix, frames[k0][0], frames[k1][0]))
    for k, v in gm.items():
        print("  %s: %s" % (k, v))


if __name__ == "__main__":
    main()
