"""The scripts in examples/python/ run (short settings) and produce what they promise."""
import json
import os
import subprocess
import sys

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
