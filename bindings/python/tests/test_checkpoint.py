"""The run checkpoint (nb_checkpoint, issue 20) through Python: a run written by build/bin/evolve is
loaded, one generation is run and advanced here, and the result is what `evolve --resume` writes
for the same generation, bit for bit. Bad files raise naming the file and the field."""
import gc
import json
import shutil
import subprocess

import pytest

import neatbiped as nb
from conftest import program


def evolve(*args):
    subprocess.run([program("evolve"), "--threads", "1", "--quiet"] + [str(a) for a in args], check=True)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """A 2-generation run (DIR) and a copy of it resumed by evolve for a third generation (DIR2)."""
    base = tmp_path_factory.mktemp("ckpt")
    run, run2 = base / "run", base / "run2"
    evolve("--pop", 16, "--gens", 2, "--out", run)
    shutil.copytree(run, run2)
    evolve("--resume", "--gens", 3, "--out", run2)
    return run, run2


def one_generation(pop, morph, trial):
    """What evolve does for a generation: trials at the harness of the schedule, the stagnation
    clocks reset while the harness changes, then advance."""
    gen = pop.generation
    h = nb.harness_strength(gen, trial.harness_gens)
    fit = pop.run_trials(morph, trial, h, 1)
    if gen > 0 and h != nb.harness_strength(gen - 1, trial.harness_gens):
        pop.reset_stagnation()
    pop.advance()
    return fit


def test_load_reads_what_evolve_wrote(runs):
    run, _ = runs
    ck = nb.Checkpoint.load(str(run / "checkpoint.json"))
    doc = json.loads((run / "checkpoint.json").read_text())
    assert ck.morph_name() == doc["evolve"]["morph"] == "female-p50"
    assert ck.command() == doc["evolve"]["command"]
    assert ck.morphology().name == "female-p50"
    rs = ck.run_state()
    assert rs.seed == int(doc["evolve"]["seed"]) and rs.gens == 2 and rs.checkpoint_every == 1
    assert rs.evaluations == doc["evolve"]["evaluations"]
    assert rs.wall_time_s == doc["evolve"]["wall_time_s"]
    assert rs.champion_generation == doc["evolve"]["champion_generation"]
    assert rs.champion_distance_m == doc["evolve"]["champion_distance_m"]
    assert rs.champion_termination_name() == doc["evolve"]["champion_termination"]
    assert ck.trial().duration_s == doc["trial"]["duration_s"]
    assert ck.trial().harness_gens == doc["trial"]["harness_gens"]
    pop = ck.population()
    assert pop.generation == 2 and len(pop) == 16
    assert json.loads(pop.to_json()) == doc["population"]


def test_save_and_to_json_give_the_same_bytes(runs, tmp_path):
    run, _ = runs
    text = (run / "checkpoint.json").read_text()
    ck = nb.Checkpoint.load(str(run / "checkpoint.json"))
    ck.save(str(tmp_path / "again.json"))
    assert (tmp_path / "again.json").read_text() == text
    assert nb.Checkpoint.from_json(ck.to_json()).to_json() == ck.to_json()
    assert ck.to_json().strip() == text.strip()


def test_one_generation_here_equals_evolve_resume(runs, tmp_path):
    run, run2 = runs
    ck = nb.Checkpoint.load(str(run / "checkpoint.json"))
    pop, morph, trial = ck.population(), ck.morphology(), ck.trial()
    one_generation(pop, morph, trial)
    ref = nb.Checkpoint.load(str(run2 / "checkpoint.json"))
    rpop = ref.population()
    assert pop.generation == rpop.generation == 3
    assert pop.to_json() == rpop.to_json()                       # the population, bit for bit
    assert pop.best_fitness.hex() == rpop.best_fitness.hex()
    # the checkpoint saves the advanced population: its "population" member is evolve's
    ck.save(str(tmp_path / "mine.json"))
    mine = json.loads((tmp_path / "mine.json").read_text())
    theirs = json.loads((run2 / "checkpoint.json").read_text())
    assert mine["population"] == theirs["population"]
    assert mine["trial"] == theirs["trial"]


def test_run_state_and_command_can_be_set(runs):
    run, _ = runs
    ck = nb.Checkpoint.load(str(run / "checkpoint.json"))
    rs = ck.run_state()
    rs.gens = 7
    rs.evaluations = 51
    ck.set_run_state(rs)
    ck.set_command("evolve --gens 7")
    doc = json.loads(ck.to_json())
    assert doc["evolve"]["gens"] == 7 and doc["evolve"]["evaluations"] == 51
    assert doc["evolve"]["command"] == "evolve --gens 7"
    rs.gens = 0
    with pytest.raises(nb.InvalidArgError, match="gens"):
        ck.set_run_state(rs)
    assert nb.RunState().gens == 500 and nb.RunState().champion_generation == -1


def test_population_view_keeps_the_checkpoint_alive(runs):
    run, _ = runs
    gc.collect()
    base = nb.live_objects()
    ck = nb.Checkpoint.load(str(run / "checkpoint.json"))
    pop = ck.population()
    g = pop[3]
    text = ck.to_json()
    del ck
    gc.collect()
    assert g.num_nodes > 0 and pop.generation == 2     # the checkpoint is still there
    assert json.loads(pop.to_json()) == json.loads(text)["population"]
    del pop
    gc.collect()
    assert g.num_nodes > 0
    del g
    gc.collect()
    assert nb.live_objects() == base


def test_bad_files_name_the_file_and_field(runs, tmp_path):
    run, _ = runs
    text = (run / "checkpoint.json").read_text()
    trunc = tmp_path / "truncated.json"
    trunc.write_text(text[:len(text) // 2])
    with pytest.raises(nb.ParseError) as e:
        nb.Checkpoint.load(str(trunc))
    assert str(trunc) in str(e.value)
    bad = tmp_path / "bad.json"
    assert '"gens":2,' in text
    bad.write_text(text.replace('"gens":2,', '"gens":"two",'))
    with pytest.raises(nb.SchemaError) as e:
        nb.Checkpoint.load(str(bad))
    assert str(bad) in str(e.value) and "gens" in str(e.value)
    with pytest.raises(nb.NeatBipedError) as e:
        nb.Checkpoint.from_json(text.replace('"gens":2,', '"gens":"two",'))
    assert "checkpoint JSON" in str(e.value) and "gens" in str(e.value)
    with pytest.raises(nb.IOFailedError, match="missing.json"):
        nb.Checkpoint.load(str(tmp_path / "missing.json"))
