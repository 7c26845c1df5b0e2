"""Long calls release the GIL: Python threads evaluating concurrently give exactly the serial
results (trials, biped step loops, a Population evaluated from a thread pool), and an object busy
in one thread refuses other threads' conflicting calls instead of racing."""
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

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


def test_population_run_trials_in_c_follows_serial_run(biped_config):
    """Population.run_trials (nb_pop_run_trials, C threads): the fitnesses of run_trial, and the same
    generations as the Python evaluation, on any number of threads."""
    m = nb.Morphology.from_name("female-p50")
    tc = nb.TrialConfig()
    tc.duration_s = 1.5

    def run(threads):
        pop = small_pop(biped_config, 4, size=10)
        fits = []
        for _ in range(2):
            want = [nb.run_trial(g, m, tc, 0.5).fitness for g in pop]
            f = pop.run_trials(m, tc, 0.5, threads=threads)
            assert list(f) == want
            fits.append(list(f))
            pop.advance()
        return pop.to_json(), fits

    def run_py():
        pop = small_pop(biped_config, 4, size=10)
        for _ in range(2):
            pop.evaluate(lambda g: nb.run_trial(g, m, tc, 0.5).fitness)
            pop.advance()
        return pop.to_json()

    one, three = run(1), run(3)
    assert one == three and one[0] == run_py()
    with pytest.raises(nb.InvalidArgError, match="harness"):
        small_pop(biped_config, 4).run_trials(m, tc, 1.5)


def test_busy_objects_refuse_other_threads(biped_config):
    """While one thread advances a Population, another's calls on it fail with StateError (or
    come before/after the advance) -- never a crash or a torn read."""
    pop = small_pop(biped_config, 9, size=300)
    for i in range(len(pop)):
        pop.set_fitness(i, float(i % 13))
    seen = {"refused": 0, "ok": 0, "last": 0, "bad": []}
    stop = threading.Event()

    def poke():
        # assertion errors in this thread would not fail the test: record them instead
        while not stop.is_set():
            try:
                g = pop.generation
                if not seen["last"] <= g <= 50:
                    seen["bad"].append(g)
                seen["last"] = g
                seen["ok"] += 1
            except nb.StateError as e:
                if "being changed by another thread" not in str(e):
                    seen["bad"].append(str(e))
                seen["refused"] += 1

    t = threading.Thread(target=poke)
    t.start()
    try:
        # advance releases the GIL, so the poking thread runs meanwhile and must be refused at
        # least once over a few advances (a run that never overlaps would prove nothing)
        for _ in range(50):
            pop.advance()
            for i in range(len(pop)):
                pop.set_fitness(i, float(i % 13))
            if seen["refused"]:
                break
    finally:
        stop.set()
        t.join()
    assert 1 <= pop.generation <= 50
    assert seen["bad"] == []
    assert seen["refused"] > 0 and seen["ok"] > 0


def test_long_calls_let_other_threads_run():
    """While a long C call runs in one thread, a Python thread keeps running: it would stand still
    for the whole call if the call held the GIL."""
    b = nb.Biped(nb.Morphology.from_name("male-p50"))
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())

    t = threading.Thread(target=count)
    t.start()
    try:
        t0 = time.perf_counter()
        b.step(10000)                       # ~0.2 s of C++ on this kind of machine
        t1 = time.perf_counter()
    finally:
        stop.set()
        t.join()
    assert abs(b.time - 10000 * b.dt) < 1e-6
    lo, hi = t0 + 0.25 * (t1 - t0), t0 + 0.75 * (t1 - t0)
    inside = sum(1 for x in ticks if lo <= x <= hi)
    assert t1 - t0 > 0.05 and inside > 100, (t1 - t0, inside)
