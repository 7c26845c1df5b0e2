"""Long calls release the GIL: Python threads evaluating concurrently give exactly the serial
results (trials, biped step loops, a Population evaluated from a thread pool), and an object busy
in one thread refuses other threads' conflicting calls instead of racing."""
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import neatbiped as nb


def small_pop(biped_config, seed, size=8):
    cfg = biped_config.copy()
    cfg.pop_size = size
    cfg.add_node_prob = 0.5
    return nb.Population(cfg, seed)


def result_tuple(r):
    return (r.fitness, r.distance_m, r.duration_s, r.termination, r.ticks)


def test_two_threads_run_trials_like_serial(biped_config):
    pop = small_pop(biped_config, 21)
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    tc.duration_s = 4.0
    jobs = [(pop[i], h) for i in range(len(pop)) for h in (0.0, 0.8)]
    serial = [result_tuple(nb.run_trial(g, m, tc, h)) for g, h in jobs]
    with ThreadPoolExecutor(max_workers=2) as ex:
        parallel = list(ex.map(lambda job: result_tuple(nb.run_trial(job[0], m, tc, job[1])), jobs))
    assert parallel == serial
    # Trial objects ticked to the end in two threads
    def run_obj(job):
        t = nb.Trial(job[0], m, tc, job[1])
        return result_tuple(t.run()), t.biped.state_hash()
    with ThreadPoolExecutor(max_workers=2) as ex:
        objs = list(ex.map(run_obj, jobs))
    assert [o[0] for o in objs] == serial
    assert [o[1] for o in objs] == [run_obj(j)[1] for j in jobs]


def test_two_threads_step_bipeds_like_serial():
    m = nb.Morphology.from_name("male-p50")

    def walk(k):
        b = nb.Biped(m)
        b.set_harness(1.0)
        tg = 0.5 + 0.1 * np.sin(np.arange(7) + k)
        for _ in range(5):
            b.set_targets(tg)
            b.step(60)
            tg = 1.0 - tg
        return b.state_hash(), b.com[0].tolist()

    serial = [walk(k) for k in range(4)]
    out = [None] * 4
    threads = [threading.Thread(target=lambda k=k: out.__setitem__(k, walk(k))) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == serial


def test_population_evaluated_from_threads_follows_serial_run(biped_config):
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    tc.duration_s = 1.5

    def run(workers):
        pop = small_pop(biped_config, 4, size=10)
        for _ in range(2):
            pop.evaluate(lambda g: nb.run_trial(g, m, tc, 0.5).fitness, workers=workers)
            pop.advance()
        return pop.to_json()

    assert run(2) == run(1)


def test_busy_objects_refuse_other_threads(biped_config):
    """While one thread advances a Population, another's calls on it fail with StateError (or
    come before/after the advance) -- never a crash or a torn read."""
    pop = small_pop(biped_config, 9, size=300)
    for i in range(len(pop)):
        pop.set_fitness(i, float(i % 13))
    seen = {"refused": 0, "ok": 0}
    stop = threading.Event()

    def poke():
        while not stop.is_set():
            try:
                g = pop.generation
                assert g in (0, 1)
                seen["ok"] += 1
            except nb.StateError as e:
                assert "being changed by another thread" in str(e)
                seen["refused"] += 1

    t = threading.Thread(target=poke)
    t.start()
    try:
        pop.advance()
    finally:
        stop.set()
        t.join()
    assert pop.generation == 1 and seen["ok"] + seen["refused"] > 0
