"""Owned objects are freed exactly once (live-object count), borrowing objects keep their parent
alive, and 10,000 create/destroy loops do not grow the process."""
import gc
import os

import numpy as np

import neatbiped as nb


def under_asan():
    """True when the extension runs under AddressSanitizer (make py-asan-test): its quarantine keeps
    freed memory, so RSS is no measure there (the live-object counts still are)."""
    with open("/proc/self/maps") as f:
        return "libasan" in f.read()


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def churn(cfg, morph, scales, n):
    for k in range(n):
        g = nb.Genome.minimal(cfg, k)
        h = nb.Genome.from_json(g.to_json())
        net = nb.Network(h)
        st = net.new_state()
        st.step(np.full(11, 0.25))
        ctrl = nb.Controller(g)
        cs = ctrl.new_state(scales)
        cs.step(np.zeros(16))
        _ = ctrl.net.num_neurons
        try:
            nb.Genome.from_json("{")  # an error path, too
        except nb.ParseError:
            pass
        del g, h, net, st, ctrl, cs
        if k % 50 == 0:
            b = nb.Biped(morph)
            b.step(2)
            t = nb.Trial(nb.Genome.minimal(cfg, k), morph)
            t.tick()
            _ = t.biped.sensors
            del b, t


def test_no_growth_over_10000_loops(biped_config):
    morph = nb.Morphology.from_name("female-p50")
    scales = morph.scales()
    base = nb.live_objects()
    churn(biped_config, morph, scales, 1000)  # warm-up: allocator pools, numpy caches
    gc.collect()
    before = rss_bytes()
    churn(biped_config, morph, scales, 10000)
    gc.collect()
    grown = rss_bytes() - before
    assert nb.live_objects() == base
    # a leak of a single genome (~2 kB) per loop would be ~20 MB
    assert under_asan() or grown < 2 * 1024 * 1024, "RSS grew by %d bytes over 10,000 loops" % grown


def test_freed_exactly_once(biped_config):
    base = nb.live_objects()
    cfg = biped_config.copy()
    cfg.pop_size = 10
    pop = nb.Population(cfg, 1)
    views = [pop[i] for i in range(10)]
    assert nb.live_objects() == base + 11
    nets = [nb.Network(v) for v in views]
    assert nb.live_objects() == base + 21
    del pop
    gc.collect()
    assert nb.live_objects() == base + 21  # the views keep the Population
    del views
    gc.collect()
    assert nb.live_objects() == base + 10
    del nets
    gc.collect()
    assert nb.live_objects() == base


def test_children_keep_parents_alive(biped_config):
    import weakref
    g = nb.Genome.minimal(biped_config, 3)
    base = nb.live_objects()
    net = nb.Network(g)
    st = net.new_state()
    wnet = weakref.ref(net)
    del net
    gc.collect()
    assert wnet() is not None and st.network is wnet()
    out = st.step(np.zeros(11))
    assert out.shape == (4,)
    del st
    gc.collect()
    assert wnet() is None and nb.live_objects() == base

    ctrl = nb.Controller(g)
    inner = ctrl.net
    cs = ctrl.new_state(nb.Morphology.from_name("male-p50").scales())
    wc = weakref.ref(ctrl)
    del ctrl
    gc.collect()
    assert wc() is not None and inner.num_inputs == 11
    cs.step(np.zeros(16))
    del inner, cs
    gc.collect()
    assert wc() is None and nb.live_objects() == base

    t = nb.Trial(g, nb.Morphology.from_name("female-p50"))
    view = t.biped
    wt = weakref.ref(t)
    del t
    gc.collect()
    assert wt() is not None and view.time == 0.0
    del view
    gc.collect()
    assert wt() is None and nb.live_objects() == base

    tc = nb.TrialConfig()
    bc = tc.biped
    dt = bc.dt
    del tc
    gc.collect()
    bc.dt = dt * 2  # still points into a live TrialConfig
    assert bc._parent.biped.dt == dt * 2


def motif_churn(n):
    m = nb.Morphology.from_name("female-p50")
    for k in range(n):
        d = nb.Digraph(6, [(0, 1), (1, 2), (2, 0), (2, 3), (3, 4), (4, 5), (5, 3), (k % 6, (k + 2) % 6)])
        d.add_edges([(1, 4), (4, 1)])
        _ = d.census(0), d.edges, d.clone(), d.randomize(None, k)[0]
        r = nb.motif_analyze(d, size=3, num_random=2, num_threads=1)
        p = nb.motif_pool([r, r])
        _ = p.random_counts, p.as_arrays(), p[3].svg("p = 1"), nb.motif_class_dot(4, k % 199), p.config
        _ = m.body_spec().seg_mass
        for bad in (lambda: nb.Digraph(3, [(0, 9)]), lambda: nb.motif_pool([r, None]),
                    lambda: d.add_edges([(0, 1), (0, 99)])):
            try:
                bad()
            except nb.InvalidArgError:
                pass
            else:
                raise AssertionError("bad input accepted")  # the error paths must really run


def test_motif_objects_do_not_leak():
    base = nb.live_objects()
    motif_churn(300)
    gc.collect()
    before = rss_bytes()
    motif_churn(3000)
    gc.collect()
    grown = rss_bytes() - before
    assert nb.live_objects() == base
    assert under_asan() or grown < 2 * 1024 * 1024, "RSS grew by %d bytes over 3,000 loops" % grown
