"""Shared fixtures: the repository root and its build folder (NB_ROOT / NB_BUILD, or found
relative to this file), the C programs the tests compare against, and small genomes."""
import os
import shutil

import pytest

import neatbiped as nb

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.environ.get("NB_ROOT", os.path.join(HERE, "..", "..", "..")))
BUILD = os.path.abspath(os.environ.get("NB_BUILD", os.path.join(ROOT, "build")))


@pytest.fixture(scope="session")
def root():
    return ROOT


def program(name):
    path = os.path.join(BUILD, "bin", name)
    if not os.access(path, os.X_OK):
        pytest.fail("%s is missing: build the programs first (make programs BUILD=%s)" % (path, BUILD))
    return path


@pytest.fixture(scope="session")
def replay_bin():
    return program("replay")


@pytest.fixture(scope="session")
def xor_bin():
    return program("xor")


@pytest.fixture(scope="session")
def biped_config():
    return nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS, nb.NB_CONTROLLER_NUM_OUTPUTS)


@pytest.fixture(scope="session")
def evolved_genomes(biped_config):
    """Genomes with hidden neurons and recurrent links: a few generations of a small population
    under an arbitrary deterministic fitness (no physics)."""
    cfg = biped_config.copy()
    cfg.pop_size = 40
    cfg.add_node_prob = 0.5
    cfg.add_conn_prob = 0.5
    cfg.self_loop_fraction = 0.3
    pop = nb.Population(cfg, 5)
    for _ in range(6):
        for i, g in enumerate(pop):
            pop.set_fitness(i, float(g.num_nodes + 0.01 * (i % 7)))
        pop.advance()
    return [g.clone() for g in pop]


def which(name):
    return shutil.which(name)
