"""The scripts in examples/python/ run (short settings) and produce what they promise (the same as the C programs)."""
import json
import os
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


def test_open_loop_gait_walks(tmp_path):
    """The body can walk: the stored open-loop sine gait covers >= 2 m in 15 s on its feet alone
    (a physics change that breaks walking fails here, before any evolution run is spent on it)."""
    out = run([os.path.join(EX, "open_loop_gait.py")], tmp_path)
    line = [l for l in out.splitlines() if l.startswith("open-loop gait on male-p50: walked ")][0]
    walked = float(line.split("walked ")[1].split(" m")[0])
    assert walked >= 2.0 and line.endswith("ended: time")
