"""XOR evolved with the fitness computed in Python. The evaluation is the one of examples/xor.c
(each pattern from a reset state, inputs held for 6 cycles, fitness (4 - sum|error|)^2), so the
run must follow build/bin/xor's exactly: same seed -> same solving generation and network."""
import json
import os
import subprocess

import pytest

import neatbiped as nb

X = ((0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0))
Y = (0.0, 1.0, 1.0, 0.0)
CYCLES = 6


def xor_fitness(genome):
    st = nb.Network(genome).new_state()
    err, solved = 0.0, True
    for x, y in zip(X, Y):
        st.reset()
        out = st.run(x, CYCLES)[0]
        err += abs(out - y)
        solved &= (out > 0.5) == (y > 0.5)
    return (4.0 - err) * (4.0 - err), solved


def evolve(cfg, seed, max_gens):
    pop = nb.Population(cfg, seed)
    for gen in range(max_gens):
        winner = None
        for i, g in enumerate(pop):
            f, ok = xor_fitness(g)
            pop.set_fitness(i, f)
            if ok and winner is None:
                winner = g.clone()
        if winner is not None:
            return gen + 1, winner
        pop.advance()
    return None, None


@pytest.mark.parametrize("seed", [3])
def test_xor_solves_like_the_c_program(root, xor_bin, seed):
    cfg = nb.NeatConfig.load(os.path.join(root, "data", "configs", "xor.json"))
    assert (cfg.num_inputs, cfg.num_outputs, cfg.pop_size) == (2, 1, 150)
    gens, winner = evolve(cfg, seed, 300)
    assert gens is not None, "XOR not solved in 300 generations"
    f, ok = xor_fitness(winner)
    assert ok and f > 9.0  # every pattern on the right side of 0.5
    c = json.loads(subprocess.run([xor_bin, "--seed", str(seed), "--json"], check=True, capture_output=True,
                                  text=True).stdout)
    assert c["solved"] is True
    assert gens == c["generations"]
    assert (winner.num_nodes, winner.num_conns) == (c["nodes"], c["conns"])
