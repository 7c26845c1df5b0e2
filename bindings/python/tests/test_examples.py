"""The scripts in examples/python/ run (short settings) and produce what they promise (the same as the C programs)."""
import json
import os

import pytest
import subprocess
import sys

import neatbiped as nb
from conftest import ROOT

EX = os.path.join(ROOT, "examples", "python")


def run(args, cwd):
    return subprocess.run([sys.executable] + args, cwd=cwd, check=True, capture_output=True, text=True).stdout


def test_xor_example(tmp_path, xor_bin):
    out = run([os.path.join(EX, "xor_evolve.py"), "--seed", "3", "--out", "w.json"], tmp_path)
    # the same run as the C program (the generation depends on lib/net's exponential, so it is not hard-coded)
    c = json.loads(subprocess.run([xor_bin, "--seed", "3", "--json"], check=True, capture_output=True, text=True).stdout)
    assert c["solved"] and ("solved in generation %d: %d nodes, %d connections" % (
        c["generations"], c["nodes"], c["conns"])) in out
    assert (tmp_path / "w.json").exists()


def test_biped_and_plot_examples(tmp_path, replay_bin):
    out = run([os.path.join(EX, "biped_evolve.py"), "--pop", "8", "--gens", "2", "--seconds", "1",
               "--out", "c.json"], tmp_path)
    assert "replay on female-p50: walked" in out
    c = subprocess.run([replay_bin, str(tmp_path / "c.json"), "--morph", "female-p50"], check=True,
                       capture_output=True, text=True).stdout
    walked = out.split("walked ")[1].split(" m")[0]
    assert ("walked %s m" % walked) in c  # the same replay as the C program
    out = run([os.path.join(EX, "plot_replay.py"), "c.json", "--seconds", "2", "--out", "r.png"], tmp_path)
    png = (tmp_path / "r.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000


def test_motif_example(tmp_path, biped_config):
    """The motif script prints the same significant motifs as build/bin/motifs and draws them."""
    from conftest import program
    cfg = biped_config.copy()
    cfg.pop_size = 30
    cfg.add_node_prob = 0.6
    cfg.add_conn_prob = 0.6
    pop = nb.Population(cfg, 8)
    for _ in range(5):
        pop.evaluate(lambda g: float(g.num_conns))
        pop.advance()
    paths = []
    for i in range(2):
        paths.append(str(tmp_path / ("g%d.json" % i)))
        pop[i].save(paths[-1])
    opts = ["--random", "100", "--switches", "10", "--seed", "4"]
    out = run([os.path.join(EX, "motif_analysis.py")] + paths + opts + ["--draw", "svg"], tmp_path)
    c = subprocess.run([program("motifs")] + paths + opts + ["--draw", str(tmp_path / "csvg")], check=True,
                       capture_output=True, text=True).stdout
    rows = lambda text: [line for line in text.splitlines() if line[:6].strip().isdigit()]
    assert rows(out) and rows(out) == rows(c) and "pooled over 2 networks" in out
    svgs = sorted(os.listdir(tmp_path / "svg"))
    assert svgs == sorted(f for f in os.listdir(tmp_path / "csvg") if f.endswith(".svg"))
    for f in svgs:
        assert (tmp_path / "svg" / f).read_text() == (tmp_path / "csvg" / f).read_text()


def test_plot_stats_example(tmp_path):
    """plot_stats.py draws an evolve run's stats.csv."""
    from conftest import program
    out_dir = tmp_path / "run"
    subprocess.run([program("evolve"), "--pop", "8", "--gens", "3", "--trial-seconds", "1", "--harness-gens", "2",
                    "--quiet", "--out", str(out_dir)], check=True, cwd=ROOT)
    out = run([os.path.join(EX, "plot_stats.py"), str(out_dir), "--out", "p.png"], tmp_path)
    assert "3 generations" in out
    png = (tmp_path / "p.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000


def test_generalize_example(tmp_path, replay_bin):
    """generalize.py sweeps body heights; on the champion's own body it walks what replay walks."""
    from conftest import program
    out_dir = tmp_path / "run"
    subprocess.run([program("evolve"), "--pop", "8", "--gens", "2", "--trial-seconds", "1", "--quiet",
                    "--out", str(out_dir)], check=True, cwd=ROOT)
    champ = str(out_dir / "champion.json")
    out = run([os.path.join(EX, "generalize.py"), champ, "--step", "45", "--out", "g.png"], tmp_path)
    assert out.count("height p") == 3                       # p5, p50, p95
    own = out.split("own body female-p50")[1].split("walked ")[1].split(" m")[0]
    c = json.loads(subprocess.run([replay_bin, champ, "--json"], check=True, capture_output=True, text=True).stdout)
    assert abs(float(own) - c["distance_m"]) < 0.006
    assert (tmp_path / "g.png").read_bytes()[:4] == b"\x89PNG"


def test_generalize_trials(tmp_path, replay_bin):
    """generalize.py --trials N: on a champion evolved under noise each body walks N draws of it, the i-th that of
    push_seed + i, and the own body's figure is their mean (what replay --push-seed gives, draw by draw)."""
    champ = os.path.join(ROOT, "data", "champions", "male-p50.json")
    out = run([os.path.join(EX, "generalize.py"), champ, "--step", "90", "--trials", "3"], tmp_path)
    assert out.count("height p") == 2 and out.count("(mean of 3;") == 2  # p5, p95
    own = float(out.split("own body male-p50")[1].split("walked ")[1].split(" m")[0])
    seed = json.load(open(champ))["trial"]["push_seed"]
    ds = [json.loads(subprocess.run([replay_bin, champ, "--json", "--push-seed", str(seed + i)], check=True,
                                    capture_output=True, text=True).stdout)["distance_m"] for i in range(3)]
    assert abs(own - sum(ds) / 3) < 0.006
    assert len(set(round(d, 3) for d in ds)) > 1  # the draws differ: the mean is not one trial's
    one = run([os.path.join(EX, "generalize.py"), champ, "--step", "90"], tmp_path)
    assert "mean of" not in one and abs(float(one.split("own body male-p50")[1].split("walked ")[1].split(" m")[0]) - ds[0]) < 0.006


@pytest.mark.parametrize("physics,least", [("v1", 2.0), ("v2", 1.0)])
def test_open_loop_gait_walks(tmp_path, physics, least):
    """The body moves on its feet: the open-loop sine gait stored for each physics covers its distance
    in 15 s on its feet alone (v1: 4.04 m, v2: 1.04 m; a physics change that breaks it fails here)."""
    out = run([os.path.join(EX, "open_loop_gait.py"), "--physics", physics], tmp_path)
    line = [l for l in out.splitlines() if l.startswith("open-loop gait on male-p50: walked ")][0]
    walked = float(line.split("walked ")[1].split(" m")[0])
    assert walked >= least and line.endswith("ended: time")


def test_gait_report(tmp_path, replay_bin):
    """gait_report.py: exact figures on a made-up CSV, and on a replay of a shipped walker figures
    that agree with the replay itself."""
    import csv as csvmod
    cols = ["time_s", "waist_z", "com_y"] + ["foot_%s_%s" % (s, a) for s in "rl" for a in "xz"] + \
        ["contact_r", "contact_l"] + ["target_" + k for k in ("spine_transverse", "hip_r_coronal", "hip_r_sagittal",
                                                              "knee_r", "hip_l_coronal", "hip_l_sagittal", "knee_l")] + \
        ["angle_" + k for k in ("hip_r_sagittal", "knee_r", "hip_l_sagittal", "knee_l")]
    rows = []
    for t in range(11):
        r = dict.fromkeys(cols, 0.0)
        r.update(time_s=0.07 * t, waist_z=1.0 + 0.01 * (t % 2), com_y=-0.1 * t / 10,
                 foot_r_x=0.1 * t, foot_r_z=0.05 if t == 4 else 0.0, foot_l_x=0.0,
                 contact_r=0 if t in (4, 5) else 1, contact_l=1,
                 target_hip_r_sagittal=float(t % 2), target_knee_r=0.5, angle_knee_r=0.1 * t)
        rows.append(r)
    with open(tmp_path / "w.csv", "w", newline="") as fh:
        w = csvmod.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    rep = json.loads(run([os.path.join(EX, "gait_report.py"), "w.csv", "--json"], tmp_path))
    assert rep["ticks"] == 10
    assert rep["waist_z_m"] == [1.0, 1.01] and rep["com_y_m"] == [-0.1, 0.0]
    fr = rep["feet"]["r"]
    assert abs(fr["max_lift_m"] - 0.05) < 1e-12 and abs(fr["air_fraction"] - 0.2) < 1e-12
    assert abs(fr["travel_m"] - 1.0) < 1e-9
    assert abs(fr["travel_on_ground_m"] - 0.7) < 1e-9     # 10 intervals, 3 touch ticks 4 or 5
    assert rep["target_reversals"]["hip_r_sagittal"] == 8 and rep["target_reversals"]["knee_r"] == 0
    assert abs(rep["angle_range_rad"]["knee_r"][1] - 1.0) < 1e-12
    # a shipped walker: the feet's travel matches the replay's distance
    champ = os.path.join(ROOT, "data", "champions", "v6", "female-p50.json")
    subprocess.run([replay_bin, champ, "--csv", str(tmp_path / "c.csv")], check=True, capture_output=True)
    rep = json.loads(run([os.path.join(EX, "gait_report.py"), "c.csv", "--json"], tmp_path))
    d = json.loads(subprocess.run([replay_bin, champ, "--json"], check=True, capture_output=True,
                                  text=True).stdout)["distance_m"]
    assert min(rep["feet"]["r"]["travel_m"], rep["feet"]["l"]["travel_m"]) >= d - 0.1
    assert rep["waist_z_m"][0] > 0.9 * rep["waist_z_m"][1]   # upright all the way


def test_farm_example_matches_one_process(tmp_path):
    """Trials in 2 worker processes, genomes sent as JSON in a shuffled order: the same population
    as a one-process run, byte for byte."""
    out = run([os.path.join(EX, "farm_evolve.py"), "--workers", "2", "--pop", "12", "--gens", "3", "--seconds", "0.5",
               "--check", "--out", "farm"], tmp_path)
    assert "one-process run: bit-identical checkpoint" in out
    assert nb.Genome.load(str(tmp_path / "farm" / "champion.json")).num_inputs == 11


def test_oscillation_probe(tmp_path):
    """The probe runs a shipped champion four ways and reports the frozen-body check."""
    champ = os.path.join(ROOT, "data", "champions", "v6", "male-p50.json")
    out = run([os.path.join(EX, "oscillation_probe.py"), champ, "--ticks", "20"], tmp_path)
    assert "body frozen at the standing pose" in out
    for label in ("closed loop", "hip sagittal angles held", "hip angles held", "contacts held"):
        assert label in out
    closed = [l for l in out.splitlines() if "closed loop" in l][0]
    # the closed loop reproduces the trial: the same CoM travel as a 20-tick replay of the champion
    c = nb.load_champion(champ)
    t = nb.Trial(c.genome, c.morph, c.trial, 0.0)
    for _ in range(20):
        t.tick()
    assert ("CoM x %.2f m" % t.biped.com[0][0]) in closed


def test_make_demo_runs(tmp_path):
    """README's first command ends with `make demo`: examples/demo.sh evolves, replays every shipped
    champion, writes the two viewer pages and names the one to open on its last line."""
    import shutil
    from conftest import BUILD
    build = tmp_path / "build"
    (build / "bin").mkdir(parents=True)
    for p in ("evolve", "replay"):
        shutil.copy(os.path.join(BUILD, "bin", p), build / "bin" / p)
    out = subprocess.run(["bash", os.path.join(ROOT, "examples", "demo.sh"), str(build)], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout.splitlines()
    assert out[-1].startswith("== to watch the walks, open "), out[-3:]
    assert (build / "demo-run" / "walker.html").stat().st_size > 50000
    assert (build / "demo-run" / "demo.html").stat().st_size > 10000


def test_harness_ablation(tmp_path):
    """harness_ablation.py on the recorded run n1's generation-54 best: with the full support it walks what
    a trial at that strength walks, and each part taken away makes it fall (the figures of data/runs/README.md)."""
    g = os.path.join(ROOT, "data", "runs", "n1-female-p50-s1", "best_gen54.json")
    out = run([os.path.join(EX, "harness_ablation.py"), g, "--harness", "0.46"], tmp_path)
    rows = {l[:30].strip(): l for l in out.splitlines()[1:]}
    c = nb.load_champion(g)
    r = nb.run_trial(c.genome, c.morph, c.trial, harness=0.46)
    assert ("%.2f m" % r.distance_m) in rows["as recorded"] and r.distance_m > 10
    for part in ("no lateral support", "no torsional support", "no vertical support", "no harness"):
        assert "(fell)" in rows[part], out
    assert "(time)" in rows["no forward tow"]   # n1 ran without the tow: nothing changes


def test_noise_robustness(tmp_path, replay_bin):
    """noise_robustness.py: without noise every seed repeats the champion's own trial (a v6 champion has no pushes);
    under noise the walk changes, and one seed's trial is the one replay runs with --output-noise and --push-seed."""
    champ = os.path.join(ROOT, "data", "champions", "v6", "male-p50.json")
    rep = json.loads(run([os.path.join(EX, "noise_robustness.py"), champ, "--seeds", "3", "--seconds", "3",
                          "--noise", "0", "0.05", "--json"], tmp_path))
    quiet, noisy = rep["levels"]
    assert quiet["trials"] == 3 and quiet["whole"] == 3 and quiet["upright_s"][0] == quiet["upright_s"][2]
    assert noisy["noise"] == 0.05 and noisy["distance_m"] != quiet["distance_m"]
    one = json.loads(run([os.path.join(EX, "noise_robustness.py"), champ, "--seeds", "1", "--seconds", "3",
                          "--noise", "0.05", "--first-seed", "7", "--json"], tmp_path))
    r = json.loads(subprocess.run([replay_bin, champ, "--seconds", "3", "--output-noise", "0.05", "--push-seed", "7",
                                   "--json"], check=True, capture_output=True, text=True).stdout)
    assert round(one["levels"][0]["distance_m"], 4) == r["distance_m"]
    sens = json.loads(run([os.path.join(EX, "noise_robustness.py"), champ, "--seeds", "1", "--seconds", "3",
                           "--noise", "0.05", "--first-seed", "7", "--kind", "sensor", "--json"], tmp_path))
    r = json.loads(subprocess.run([replay_bin, champ, "--seconds", "3", "--sensor-noise", "0.05", "--push-seed", "7",
                                   "--json"], check=True, capture_output=True, text=True).stdout)
    assert sens["kind"] == "sensor" and round(sens["levels"][0]["distance_m"], 4) == r["distance_m"]
    bad = subprocess.run([sys.executable, os.path.join(EX, "noise_robustness.py"), champ, "--noise", "0.3"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "--noise 0.3" in bad.stderr
