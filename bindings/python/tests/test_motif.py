"""Motif analysis from Python: censuses with known counts (3-cycle, feed-forward loop, brute force
over node sets), the class table, determinism, equality with build/bin/motifs --json on the same
genomes (single and pooled), random networks, the GIL released during analysis, and bad input
raising the library's message without changing anything."""
import itertools
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import neatbiped as nb
from conftest import BUILD, ROOT, program

# 3-node class ids (motif.h): 0 out-star, 1 chain, 3 in-star, 4 feed-forward loop, 8 3-cycle, 12 complete
OUT_STAR, CHAIN, IN_STAR, FFL, CYCLE, COMPLETE = 0, 1, 3, 4, 8, 12
MFINDER_IDS3 = [6, 12, 14, 36, 38, 46, 74, 78, 98, 102, 108, 110, 238]


def expect(nonzero, n=13):
    v = np.zeros(n, dtype=np.uint64)
    for k, c in nonzero.items():
        v[k] = c
    return v.tolist()


def test_three_cycle_census():
    g = nb.Digraph(3, [(0, 1), (1, 2), (2, 0)])
    assert (g.num_nodes, g.num_edges, g.num_mutual) == (3, 3, 0)
    c = g.census(3)
    assert c.dtype == np.uint64 and c.shape == (13,)
    # non-induced (MAVisto F1): the cycle itself and its 3 two-edge chains
    assert c.tolist() == expect({CYCLE: 1, CHAIN: 3})
    assert g.census(3, induced=True).tolist() == expect({CYCLE: 1})
    assert g.census(4).tolist() == [0] * 199  # 3 nodes: no 4-node subgraph
    both = g.census(0)
    assert both.shape == (212,) and both[:13].tolist() == c.tolist() and not both[13:].any()


def test_feed_forward_loop_census():
    g = nb.Digraph(3, np.array([[0, 1], [0, 2], [1, 2]]))
    # non-induced: the FFL contains one out-star (0), one chain (0->1->2) and one in-star (2)
    assert g.census(3).tolist() == expect({FFL: 1, OUT_STAR: 1, CHAIN: 1, IN_STAR: 1})
    assert g.census(3, induced=True).tolist() == expect({FFL: 1})
    # self-loops and repeats are dropped
    h = nb.Digraph(3, [(0, 1), (0, 2), (1, 2), (1, 1), (0, 1)])
    assert h == g and h.num_edges == 3 and h.edges.tolist() == [[0, 1], [0, 2], [1, 2]]


def brute_force_induced(n, edges, k):
    """Induced census by enumerating every k-node set (Python reference)."""
    E = set(map(tuple, edges))
    counts = np.zeros(nb.motif_num_classes(k), dtype=np.uint64)
    for nodes in itertools.combinations(range(n), k):
        code = 0
        for i, a in enumerate(nodes):
            for j, b in enumerate(nodes):
                if a != b and (a, b) in E:
                    code |= 1 << (i * k + j)
        cid = nb.motif_class_of_code(k, code)
        if cid >= 0:
            counts[cid] += 1
    return counts.tolist()


def brute_force_noninduced(induced, k):
    """Non-induced counts from induced ones through the containment matrix."""
    n = nb.motif_num_classes(k)
    return [int(sum(induced[a] * nb.motif_containment(k, a, b) for a in range(n))) for b in range(n)]


def test_census_equals_brute_force():
    rng = np.random.default_rng(5)
    n = 11
    edges = [(a, b) for a in range(n) for b in range(n) if a != b and rng.random() < 0.25]
    g = nb.Digraph(n, edges)
    for k in (3, 4):
        ind = brute_force_induced(n, edges, k)
        assert g.census(k, induced=True).tolist() == ind
        assert g.census(k).tolist() == brute_force_noninduced(ind, k)
    assert sum(ind) > 50  # the graph is dense enough for the test to mean something


def test_class_table():
    assert (nb.motif_num_classes(3), nb.motif_num_classes(4), nb.motif_num_classes(5)) == (13, 199, 0)
    assert (nb.motif_num_motifs(3), nb.motif_num_motifs(4), nb.motif_num_motifs(0)) == (13, 199, 212)
    assert [c.code for c in nb.motif_classes(3)] == MFINDER_IDS3
    rows = [line.split("\t") for line in open(os.path.join(ROOT, "tests", "vectors", "motif_classes.tsv"))
            if not line.startswith("#")]
    classes = nb.motif_classes(0)
    assert len(rows) == len(classes) == 212
    for r, c in zip(rows, classes):
        assert [int(x) for x in r[:6]] == [c.size, c.class_id, c.code, c.igraph_isoclass, c.num_edges, c.num_mutual]
        assert nb.motif_class_of_code(c.size, c.code) == c.id
        assert nb.motif_class_of_igraph(c.size, c.igraph_isoclass) == c.id
    # a labelled, non-canonical 3-cycle 0->2->1->0 (bits 0*3+2, 2*3+1, 1*3+0)
    assert nb.motif_class_of_code(3, (1 << 2) | (1 << 7) | (1 << 3)) == CYCLE
    assert nb.motif_class_of_code(3, 1 << 1) == -1  # one edge: not connected on 3 nodes
    assert nb.motif_containment(3, COMPLETE, CYCLE) == 2 and nb.motif_containment(3, FFL, CHAIN) == 1
    assert nb.motif_containment(3, CYCLE, FFL) == 0


def test_drawings():
    c = nb.motif_class(3, FFL)
    svg = c.svg("p = 0.003")
    assert svg.startswith("<?xml") and "<svg" in svg and "p = 0.003" in svg and svg.rstrip().endswith("</svg>")
    assert svg == nb.motif_class_svg(3, FFL, "p = 0.003")
    dot = c.dot()
    assert dot.startswith("digraph") and dot == nb.motif_class_dot(3, FFL) and "p = " not in dot
    assert dot.count("->") == 3
    big = nb.motif_class(4, 198).dot("caption")  # the complete 4-node class: 12 arrows
    assert "caption" in big and big.count("->") == 12


@pytest.fixture(scope="module")
def genomes(evolved_genomes):
    """Two evolved genomes with hidden neurons and recurrent links."""
    gs = sorted(evolved_genomes, key=lambda g: (-g.num_nodes, -g.num_conns))[:2]
    assert gs[0].num_nodes > 17
    return gs


def test_genome_graph(genomes):
    g = genomes[0]
    d = g.digraph()
    assert d.num_nodes == g.num_nodes
    want = {(c._from, c.to) for c in g.conns if c._from != c.to}
    assert set(map(tuple, d.edges.tolist())) == want and d.num_edges == len(want)
    for v in range(d.num_nodes):
        assert d.out_degree(v) == sum(1 for a, _ in want if a == v)
        assert d.in_degree(v) == sum(1 for _, b in want if b == v)
    assert d.num_mutual == sum(1 for a, b in want if a < b and (b, a) in want)


def stat_tuple(s):
    return tuple(s)


def test_analysis_is_deterministic(genomes):
    cfg = nb.MotifConfig(num_random=60, seed=11, switches_per_edge=20, num_threads=2)
    a = nb.motif_analyze(genomes[0], cfg)
    b = genomes[0].motifs(cfg)
    one = nb.motif_analyze(genomes[0].digraph(), cfg, num_threads=1)
    assert cfg.num_threads == 2  # keyword overrides work on a copy
    assert len(a) == 212 and a.num_random == 60 and a.config == cfg
    for r in (b, one):
        assert [stat_tuple(s) for s in r] == [stat_tuple(s) for s in a]
        assert np.array_equal(r.random_counts, a.random_counts)
    other = nb.motif_analyze(genomes[0], cfg, seed=12)
    assert np.array_equal(other.real_counts, a.real_counts)
    assert not np.array_equal(other.random_counts, a.random_counts)
    # the columns agree with the counts and the statistics
    rc = a.random_counts.astype(float)
    assert a.random_counts.shape == (60, 212) and a.random_counts.dtype == np.uint64
    assert a.real.tolist() == a.real_counts.astype(float).tolist()
    assert a.real_counts.tolist() == genomes[0].digraph().census(0).tolist()  # non-induced by default
    assert np.allclose(a.mean, rc.mean(axis=0), rtol=1e-12, atol=0)
    assert np.allclose(a.sd, rc.std(axis=0, ddof=1), rtol=1e-9, atol=1e-12)
    assert a.p.tolist() == (rc >= a.real_counts.astype(float)).mean(axis=0).tolist()
    cols = a.as_arrays()
    assert list(cols) == ["size", "class_id", "code", "igraph_isoclass", "real", "mean", "sd", "z", "p"]
    assert cols["size"].tolist() == [3] * 13 + [4] * 199 and cols["class_id"].tolist() == list(range(13)) + list(range(199))
    s = a[-1]
    assert isinstance(s, nb.MotifStat) and (s.size, s.class_id, s.code) == (4, 198, nb.motif_class(4, 198).code)
    assert a.significant(1.01) == list(a) and all(x.p < 0.05 for x in a.significant())
    with pytest.raises(IndexError):
        a[212]
    with pytest.raises(ValueError):
        a.real[0] = 1.0  # the columns are read-only


def motifs_cli(paths, *args):
    cmd = [program("motifs")] + list(paths) + ["--json"] + list(args)
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def g10(v):
    """A value as the CLI's JSON prints it (%.10g; non-finite -> null)."""
    return float("%.10g" % v) if np.isfinite(v) else None


def assert_same_as_cli(result, net):
    assert len(net["motifs"]) == len(result)
    for m, s in zip(net["motifs"], result):
        assert (m["size"], m["class"], m["code"], m["igraph_isoclass"]) == (s.size, s.class_id, s.code, s.igraph_isoclass)
        assert [m[k] for k in ("real", "mean", "sd", "z", "p")] == [g10(v) for v in (s.real, s.mean, s.sd, s.z, s.p)]
        assert m["significant"] == (s.p < 0.05)
    assert net["significant"] == len(result.significant())


@pytest.mark.parametrize("null,induced", [("mutual", False), ("degree", True)])
def test_analysis_equals_motifs_cli(tmp_path, genomes, null, induced):
    paths = []
    for i, g in enumerate(genomes):
        paths.append(str(tmp_path / ("g%d.json" % i)))
        g.save(paths[-1])
    args = ["--random", "80", "--seed", "7", "--switches", "15", "--threads", "2", "--null", null]
    args.append("--induced" if induced else "--noninduced")
    cli = motifs_cli(paths, *args)
    cfg = nb.MotifConfig(num_random=80, switches_per_edge=15, null_model=null, induced=induced, num_threads=2)
    results = []
    for i, (g, net) in enumerate(zip(genomes, cli["networks"])):
        r = nb.motif_analyze(nb.Genome.load(paths[i]), cfg, seed=7 + i)  # the CLI's network i uses seed + i
        d = g.digraph()
        assert (net["nodes"], net["edges"], net["mutual_pairs"]) == (d.num_nodes, d.num_edges, d.num_mutual)
        assert_same_as_cli(r, net)
        results.append(r)
    pooled = nb.motif_pool(results)
    assert_same_as_cli(pooled, cli["pooled"])
    assert pooled.real_counts.tolist() == (results[0].real_counts + results[1].real_counts).tolist()
    assert np.array_equal(pooled.random_counts, results[0].random_counts + results[1].random_counts)
    assert nb.motif_pool(r for r in results)[5] == pooled[5]  # any iterable


def test_random_networks(genomes):
    d = genomes[0].digraph()
    cfg = nb.MotifConfig(num_random=5, seed=3, switches_per_edge=30)
    res = nb.motif_analyze(d, cfg)
    for i in range(5):
        r, accepted = d.randomize(cfg, i)
        assert isinstance(r, nb.Digraph) and accepted > 0
        assert r.census(0).tolist() == res.random_counts[i].tolist()  # random network i of the analysis
        assert [r.out_degree(v) for v in range(d.num_nodes)] == [d.out_degree(v) for v in range(d.num_nodes)]
        assert [r.in_degree(v) for v in range(d.num_nodes)] == [d.in_degree(v) for v in range(d.num_nodes)]
        assert r.num_mutual == d.num_mutual  # the mutual null keeps mutual pairs
    assert d.randomize(cfg, 2)[0] == d.randomize(cfg, 2)[0] and d.randomize(cfg, 1)[0] != d.randomize(cfg, 2)[0]


def test_analysis_releases_the_gil(genomes):
    """While one thread analyses a graph, the main thread runs and finds the graph busy."""
    d = genomes[0].digraph()
    u, v = map(int, d.edges[0])
    done, seen = threading.Event(), {"refused": 0}
    out = {}

    def work():
        out["r"] = nb.motif_analyze(d, num_random=400, switches_per_edge=50, num_threads=1, size=4)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        try:
            d.add_edge(u, v)  # an edge already there: a no-op when the graph is free
        except nb.StateError as e:
            assert "in use by another thread" in str(e)
            seen["refused"] += 1
            if seen["refused"] > 3:
                break
    t.join()
    assert seen["refused"] > 0, "the analysis held the GIL (or the graph was not guarded)"
    assert out["r"].num_random == 400 and d == genomes[0].digraph()


def test_bad_input_raises_the_c_message(genomes, biped_config):
    with pytest.raises(nb.InvalidArgError, match=r"nb_digraph_add_edge: edge 0 -> 5 has a node out of range 0\.\.2"):
        nb.Digraph(3, [(0, 1), (0, 5)])
    with pytest.raises(nb.InvalidArgError, match="num_nodes = -1 is out of range"):
        nb.Digraph(-1)
    with pytest.raises(nb.InvalidArgError, match="pairs"):
        nb.Digraph(3, [(0, 1, 2)])
    with pytest.raises(nb.InvalidArgError, match="integers"):
        nb.Digraph(3, [(0.0, 1.0)])
    with pytest.raises(nb.InvalidArgError, match="out of range"):
        nb.Digraph(3, [(0, 2 ** 40)])
    g = nb.Digraph(3, [(0, 1)])
    with pytest.raises(nb.InvalidArgError, match=r"edge 1 \(2 -> 3\) has a node out of range 0\.\.2; no edge added"):
        g.add_edges([(1, 2), (2, 3)])
    assert g.edges.tolist() == [[0, 1]]  # all or none
    with pytest.raises(nb.InvalidArgError, match="out of range"):
        g.add_edge(0, 3)
    g.add_edges([(1, 2), (2, 0)])
    assert g == nb.Digraph(3, [(0, 1), (1, 2), (2, 0)])
    with pytest.raises(nb.InvalidArgError, match="size = 5"):
        g.census(5)
    # configuration errors name the field and the value
    with pytest.raises(nb.InvalidArgError, match=r"motif config: num_random = 0 \(expected 1\.\.100000000\)"):
        nb.MotifConfig(num_random=0).validate()
    with pytest.raises(nb.InvalidArgError, match=r"motif config: size = 5 \(expected 3, 4 or 0 for both\)"):
        nb.motif_analyze(g, size=5)
    with pytest.raises(nb.InvalidArgError, match="switches_per_edge = -1"):
        g.randomize(nb.MotifConfig(switches_per_edge=-1), 0)
    with pytest.raises(nb.InvalidArgError, match="index = -1 < 0"):
        g.randomize(None, -1)
    with pytest.raises(nb.InvalidArgError, match="'sideways'"):
        nb.MotifConfig(null_model="sideways")
    with pytest.raises(TypeError, match="no field 'randoms'"):
        nb.MotifConfig(randoms=10)
    with pytest.raises(nb.InvalidArgError, match="a Digraph is required"):
        nb.motif_analyze(None)
    # pooling
    r3 = nb.motif_analyze(g, size=3, num_random=20)
    r4 = nb.motif_analyze(g, size=4, num_random=20)
    with pytest.raises(nb.InvalidArgError, match="result 1 has size 4, induced 0, num_random 20; result 0 has 3, 0, 20"):
        nb.motif_pool([r3, r4])
    with pytest.raises(nb.InvalidArgError, match="result 1 is NULL"):
        nb.motif_pool([r3, None])
    with pytest.raises(nb.InvalidArgError, match="n = 0 results"):
        nb.motif_pool([])
    with pytest.raises(TypeError, match="item 1 is a str, not a MotifResult"):
        nb.motif_pool([r3, "r4"])
    # classes
    with pytest.raises(nb.InvalidArgError, match="class id 13 outside"):
        nb.motif_class(3, 13)
    with pytest.raises(nb.InvalidArgError, match="no 5-node class 0"):
        nb.motif_class_svg(5, 0)
    # a stale genome view
    cfg = biped_config.copy()
    cfg.pop_size = 4
    pop = nb.Population(cfg, 1)
    v = pop[0]
    for i in range(4):
        pop.set_fitness(i, 1.0)
    pop.advance()
    with pytest.raises(nb.StateError, match="stale genome view"):
        nb.motif_analyze(v)


def test_objects_freed_and_copies(genomes):
    import copy
    import gc
    import pickle
    base = nb.live_objects()
    d = genomes[1].digraph()
    r = nb.motif_analyze(d, size=3, num_random=10)
    rr = d.randomize(None, 0)[0]
    p = nb.motif_pool([r, r])
    assert nb.live_objects() == base + 4
    for e in (d.clone(), copy.copy(d), copy.deepcopy(d), pickle.loads(pickle.dumps(d))):
        assert e == d and e is not d
    c = nb.MotifConfig(size=4, seed=2 ** 63 + 5, null_model="degree")
    assert pickle.loads(pickle.dumps(c)) == c and c.seed == 2 ** 63 + 5
    del d, r, rr, p, e
    gc.collect()
    assert nb.live_objects() == base
