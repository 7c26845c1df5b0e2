"""Genome <-> JSON round trips, genome accessors and views."""
import copy
import json
import pickle

import pytest

import neatbiped as nb


def test_minimal_genome_shape(biped_config):
    g = nb.Genome.minimal(biped_config, 7)
    # node 0 bias, node 1 side bias, 11 inputs, 4 outputs; every bias/input to every output
    assert (g.num_inputs, g.num_outputs, g.num_nodes, g.num_conns) == (11, 4, 17, 13 * 4)
    kinds = [n.kind for n in g.nodes]
    assert kinds == [nb.NB_NODE_BIAS] * 2 + [nb.NB_NODE_INPUT] * 11 + [nb.NB_NODE_OUTPUT] * 4
    r = biped_config.init_weight_range
    assert all(-r <= c.weight <= r for c in g.conns)
    assert sorted((c._from, c.to) for c in g.conns) == sorted((i, o) for i in range(13) for o in range(13, 17))


def test_json_round_trip_minimal(biped_config):
    g = nb.Genome.minimal(biped_config, 123)
    text = g.to_json()
    doc = json.loads(text)
    assert doc["schema"] == "neatbiped.genome" and doc["version"] == 1
    h = nb.Genome.from_json(text)
    assert h.to_json() == text
    assert h == g
    assert [(c.marker, c._from, c.to, c.weight) for c in h.conns] == [(c.marker, c._from, c.to, c.weight) for c in g.conns]


def test_json_round_trip_evolved(evolved_genomes):
    grown = [g for g in evolved_genomes if g.num_nodes > 17]
    assert grown, "the fixture should grow hidden neurons"
    for g in evolved_genomes:
        text = g.to_json()
        h = nb.Genome.from_json(text)
        assert h.to_json() == text
        assert [(n.marker, n.kind, n.born) for n in h.nodes] == [(n.marker, n.kind, n.born) for n in g.nodes]
        assert [(c.marker, c._from, c.to, c.weight, c.born) for c in h.conns] == \
               [(c.marker, c._from, c.to, c.weight, c.born) for c in g.conns]


def test_file_round_trip_and_network_equivalence(tmp_path, evolved_genomes):
    g = max(evolved_genomes, key=lambda x: x.num_nodes)
    path = str(tmp_path / "g.json")
    g.save(path)
    h = nb.Genome.load(path)
    assert h == g and h.to_json() == g.to_json()
    # the reloaded genome computes bit-identical activations
    sa, sb = nb.Network(g).new_state(), nb.Network(h).new_state()
    for k in range(20):
        x = [((k * 7 + i) % 5) / 4.0 - 0.5 for i in range(g.num_inputs)]
        assert sa.step(x).tolist() == sb.step(x).tolist()
    assert sa.activations.tolist() == sb.activations.tolist()


def test_pickle_copy_and_clone(evolved_genomes):
    g = evolved_genomes[0]
    for h in (pickle.loads(pickle.dumps(g)), copy.copy(g), copy.deepcopy(g), g.clone()):
        assert h == g and h is not g and not h.is_view


def test_population_views(biped_config):
    cfg = biped_config.copy()
    cfg.pop_size = 12
    pop = nb.Population(cfg, 3)
    assert len(pop) == 12 and pop.generation == 0
    v = pop[5]
    assert v.is_view and v.is_valid and v.view_index == 5 and v.view_generation == 0
    assert v == pop.genome(5) and pop[-1] == pop[11]
    with pytest.raises(IndexError):
        pop[12]
    keep = v.clone()
    text = v.to_json()
    for i in range(len(pop)):
        pop.set_fitness(i, 1.0 + i)
    pop.advance()
    assert pop.generation == 1
    assert not v.is_valid
    with pytest.raises(nb.StateError, match="stale genome view: individual 5 of generation 0"):
        v.to_json()
    with pytest.raises(nb.StateError):
        nb.Network(v)
    assert keep.to_json() == text  # the clone survived the advance
    best = pop.best()
    assert best is not None and best[1] == 12.0 and not best[0].is_view


def test_view_keeps_population_alive(biped_config):
    cfg = biped_config.copy()
    cfg.pop_size = 8
    pop = nb.Population(cfg, 1)
    v = pop[3]
    text = pop[3].to_json()
    del pop  # the view holds the Population
    import gc
    gc.collect()
    assert v.to_json() == text


def test_distance(biped_config, evolved_genomes):
    a, b = evolved_genomes[0], evolved_genomes[-1]
    assert a.distance(a, biped_config) == 0.0
    assert a.distance(b, biped_config) == pytest.approx(b.distance(a, biped_config))
    assert a.distance(b, biped_config) > 0.0


def test_content_hash_and_stanley_distance(biped_config, evolved_genomes):
    a, b = evolved_genomes[0], evolved_genomes[-1]
    assert a.content_hash() == nb.Genome.from_json(a.to_json()).content_hash()
    assert a.content_hash() != b.content_hash()
    cfg = biped_config.copy()
    cfg.compat_form = 1
    cfg.compat_norm_min_genes = 10 ** 6  # N = 1: the unmatched genes count in full
    assert a.distance(b, cfg) > a.distance(b, biped_config)


def test_export_c_options(tmp_path, biped_config):
    g = nb.Genome.minimal(biped_config, 4)
    plain = g.export_c_text()
    assert "nbc_default_scales" not in plain and "nbc_state_step" in plain
    sc = nb.Morphology.from_name("male-p50").scales()
    src = g.export_c_text(prefix="walk_", scales=sc, header_name="w.h")
    assert "walk_default_scales" in src and '#include "w.h"' in src
    assert ("%.17g" % sc.waist_height) in src or repr(sc.waist_height) in src
    hdr = g.export_c_text(header=1, prefix="walk_", scales=sc)
    assert "walk_default_scales" in hdr and "WALK_NUM_SENSORS" in hdr
    c = tmp_path / "ctl.c"
    g.export_c(str(c), prefix="walk_", header_name="ctl_api.h", scales=sc)
    assert '#include "ctl_api.h"' in c.read_text() and (tmp_path / "ctl.h").exists()
    with pytest.raises(nb.InvalidArgError, match="prefix"):
        g.export_c_text(prefix="9bad")


def test_getters_are_properties(biped_config):
    """Argument-free getters are properties; calls with arguments or work stay methods."""
    g = nb.Genome.minimal(biped_config, 1)
    pop = nb.Population(biped_config, 1)
    net = nb.Network(g)
    for obj, names in ((g, "num_inputs num_outputs num_nodes num_conns is_view is_valid view_index view_generation "
                           "nodes conns"),
                       (pop, "size generation best_fitness"), (net, "num_inputs num_outputs num_neurons num_conns")):
        for n in names.split():
            assert isinstance(getattr(type(obj), n), property), (type(obj).__name__, n)
    assert (g.num_inputs, g.is_view, g.view_index, pop.generation, len(pop), pop.size) == (11, False, -1, 0, 512, 512)
    assert callable(pop.stats) and callable(pop.config) and callable(g.to_json)


def test_files_and_sizes(tmp_path, biped_config, evolved_genomes):
    p = str(tmp_path / "t.json")
    nb.write_file_atomic(p, '{"a": "\u00e9"}')
    assert nb.read_file(p) == '{"a": "\u00e9"}' and open(p, encoding="utf-8").read() == '{"a": "\u00e9"}'
    with pytest.raises(nb.IOFailedError, match="nowhere/t.json"):
        nb.read_file(str(tmp_path / "nowhere" / "t.json"))
    with pytest.raises(nb.IOFailedError, match="nowhere"):
        nb.write_file_atomic(str(tmp_path / "nowhere" / "t.json"), "x")
    assert nb.read_file(p) == '{"a": "\u00e9"}'  # the failed write changed nothing
    # memory a host must supply: grows with the network
    small, big = nb.Genome.minimal(biped_config, 1), max(evolved_genomes, key=lambda g: g.num_conns)
    assert 0 < nb.Network.compiled_size(small) < nb.Network.compiled_size(big)
    assert 0 < nb.Network(small).state_size < nb.Network(big).state_size
    assert nb.Controller(big).state_size >= 2 * nb.Network(big).state_size  # two networks' activations


def test_reset_stagnation(biped_config):
    def run(reset):
        cfg = biped_config.copy()
        cfg.pop_size = 30
        cfg.stagnation_gens = 2
        pop = nb.Population(cfg, 6)
        for gen in range(6):
            pop.evaluate(lambda g: 1.0 + 0.001 * g.num_conns)
            if reset and gen > 0:
                before = pop.to_json()
                pop.reset_stagnation()
                assert pop.to_json() != before  # the records are part of the checkpoint
            pop.advance()
        return pop.to_json()

    assert run(True) == run(True)
    assert run(True) != run(False)


def test_population_from_genome(biped_config, evolved_genomes):
    """Population.from_genome (nb_pop_create_from_genome): individual 0 is the genome, the others its copies with
    the weights mutated (same genes, other weights); the same seed gives the same run; the wrong shape is refused."""
    g = max(evolved_genomes, key=lambda x: x.num_nodes)
    cfg = biped_config.copy()
    cfg.pop_size = 12
    pop = nb.Population.from_genome(cfg, 3, g)
    assert len(pop) == 12 and pop.generation == 0
    assert pop[0].content_hash() == g.content_hash() and pop[0].to_json() == g.to_json()
    for h in list(pop)[1:]:
        assert [c.marker for c in h.conns] == [c.marker for c in g.conns]
        assert h.content_hash() != g.content_hash()
    again = nb.Population.from_genome(cfg, 3, g)
    for p in (pop, again):
        p.evaluate(lambda x: 1.0 + 0.001 * x.num_conns)
        p.advance()
    assert pop.to_json() == again.to_json()
    other = nb.NeatConfig(nb.NB_CONTROLLER_NUM_INPUTS + 2, nb.NB_CONTROLLER_NUM_OUTPUTS)
    with pytest.raises(nb.InvalidArgError, match="the genome has 11 inputs and 4 outputs"):
        nb.Population.from_genome(other, 1, g)
    with pytest.raises(nb.InvalidArgError):
        nb.Population.from_genome(cfg, 1, None)
