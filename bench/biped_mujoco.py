"""Bench peer: the same biped (exported MJCF) stepped by MuJoCo, one thread, the model's dt.
usage: biped_mujoco.py MODEL.xml [seconds-per-run] [runs] [--targets FILE --period S]
Standing (default): every actuator holds the standing pose. --targets: the 15 servo targets of a
walking replay (walk_bench --targets: one line per control tick, rad, nb_dof order, the actuators'
order) are applied every `period` seconds, open loop, for the replay's length: the same motion's
actuation and contacts (the open-loop body need not walk as the closed-loop one did).
Prints steps_per_s, sim_rate, stood (standing runs)."""
import statistics
import sys
import time

import mujoco


def main():
    args = sys.argv[1:]
    targets, period = None, 0.07
    if "--targets" in args:
        k = args.index("--targets")
        targets = [[float(x) for x in line.split()] for line in open(args[k + 1]) if line.strip()]
        del args[k:k + 2]
    if "--period" in args:
        k = args.index("--period")
        period = float(args[k + 1])
        del args[k:k + 2]
    path = args[0]
    secs = float(args[1]) if len(args) > 1 else 10.0
    runs = int(args[2]) if len(args) > 2 else 5
    model = mujoco.MjModel.from_xml_path(path)
    waist = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "waist")
    per_tick = int(round(period / model.opt.timestep))
    n = len(targets) * per_tick if targets else int(round(secs / model.opt.timestep))
    rates, stood = [], True
    for _ in range(runs):
        data = mujoco.MjData(model)
        data.ctrl[:] = 0.0  # the standing pose: every joint's target is 0
        mujoco.mj_forward(model, data)
        z0 = data.xipos[waist][2]
        t0 = time.perf_counter()
        if targets:
            for tg in targets:
                data.ctrl[:] = tg
                mujoco.mj_step(model, data, nstep=per_tick)
        else:
            mujoco.mj_step(model, data, nstep=n)
        t1 = time.perf_counter()
        z = data.xipos[waist][2]
        stood = stood and (0.95 * z0 < z < 1.05 * z0)
        rates.append(n / (t1 - t0))
    print(f"# MuJoCo {mujoco.__version__}, dt {model.opt.timestep:.6f} s, {model.njnt} joints, "
          f"{model.nu} actuators, {n} steps per run, {runs} runs{', replayed targets' if targets else ''}")
    med = statistics.median(rates)
    print(f"steps_per_s {med:.0f}\nsim_rate {med * model.opt.timestep:.1f}\nstood {int(stood)}")


if __name__ == "__main__":
    main()
