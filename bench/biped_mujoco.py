"""Bench peer: the same biped (exported MJCF) stepped by MuJoCo, one thread, the same dt.
usage: biped_mujoco.py MODEL.xml [seconds-per-run] [runs]; prints steps_per_s, sim_rate, stood."""
import statistics
import sys
import time

import mujoco


def main():
    path = sys.argv[1]
    secs = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    model = mujoco.MjModel.from_xml_path(path)
    waist = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "waist")
    n = int(round(secs / model.opt.timestep))
    rates, stood = [], True
    for _ in range(runs):
        data = mujoco.MjData(model)
        data.ctrl[:] = 0.0  # the standing pose: every joint's target is 0
        mujoco.mj_forward(model, data)
        z0 = data.xipos[waist][2]
        t0 = time.perf_counter()
        mujoco.mj_step(model, data, nstep=n)
        t1 = time.perf_counter()
        z = data.xipos[waist][2]
        stood = stood and (0.95 * z0 < z < 1.05 * z0)
        rates.append(n / (t1 - t0))
    print(f"# MuJoCo {mujoco.__version__}, dt {model.opt.timestep:.6f} s, {model.njnt} joints, "
          f"{model.nu} actuators, {n} steps per run, {runs} runs")
    med = statistics.median(rates)
    print(f"steps_per_s {med:.0f}\nsim_rate {med * model.opt.timestep:.1f}\nstood {int(stood)}")


if __name__ == "__main__":
    main()
