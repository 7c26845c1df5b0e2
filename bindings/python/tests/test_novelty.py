"""NoveltyArchive and novelty_blend (include/neatbiped/novelty.h): values against the C definition on
hand-computable cases, the archive's ring and its JSON round trip, and bad input raising with the
archive unchanged."""
import gc
import math
import random

import numpy as np
import pytest

import neatbiped as nb

THREE = [0.0, 0.0, 3.0, 4.0, 6.0, 8.0]   # (0, 0), (3, 4), (6, 8): 5 apart in a row


def novelty_by_definition(rows, archive, k):
    """nb_novelty_score's definition: the mean distance to the k nearest of the other rows and the archive."""
    out = []
    for i, x in enumerate(rows):
        d = sorted(math.dist(x, y) for y in [r for j, r in enumerate(rows) if j != i] + archive)[:k]
        out.append(sum(d) / len(d) if d else 0.0)
    return out


def blend_by_definition(f, n, w, base):
    def scaled(v):
        lo, hi = min(v), max(v)
        return [(x - lo) / (hi - lo) if hi > lo else 0.0 for x in v]
    return [base + (1 - w) * a + w * b for a, b in zip(scaled(f), scaled(n))]


def test_score_three_in_a_row():
    a = nb.NoveltyArchive(2, 10)
    assert (a.dims, a.capacity, a.size, len(a)) == (2, 10, 0, 0)
    s = a.score(THREE, 1)
    assert isinstance(s, np.ndarray) and s.dtype == np.float64
    assert s.tolist() == [5.0, 5.0, 5.0]
    assert a.score(THREE, 2).tolist() == [7.5, 5.0, 7.5]          # (5 + 10) / 2 at the ends
    assert a.score(THREE, 5).tolist() == [7.5, 5.0, 7.5]          # fewer neighbours than k: all of them
    assert a.score([1.0, 2.0], 1).tolist() == [0.0]               # no neighbour at all
    assert a.score([], 1).tolist() == []
    assert a.size == 0                                            # scoring does not change the archive


def test_add_keeps_the_lowest_index_most_novel():
    a = nb.NoveltyArchive(2, 10)
    a.add(THREE, a.score(THREE, 1), 1)                            # three equal novelties: index 0
    assert a.size == 1 and a.entry(0).tolist() == [0.0, 0.0]
    assert a.score(THREE, 1).tolist() == [0.0, 5.0, 5.0]          # (0, 0) is now in the archive
    assert a.score(THREE, 2).tolist() == [2.5, 5.0, 7.5]
    a.add(THREE, [1.0, 3.0, 3.0], 2)                              # the two most novel, index 1 first
    assert [a.entry(i).tolist() for i in range(a.size)] == [[0.0, 0.0], [3.0, 4.0], [6.0, 8.0]]
    a.add(THREE, [1.0, 3.0, 3.0], 0)
    assert a.size == 3


def test_a_full_archive_drops_the_oldest():
    a = nb.NoveltyArchive(1, 2)
    for v in (1.0, 2.0, 3.0):
        a.add([v], [0.0], 1)
    assert a.size == 2 and [a.entry(0)[0], a.entry(1)[0]] == [2.0, 3.0]
    none = nb.NoveltyArchive(1, 0)                                # capacity 0 keeps nothing
    none.add([1.0], [0.0], 1)
    assert none.size == 0 and none.score([1.0, 4.0], 1).tolist() == [3.0, 3.0]


def test_score_matches_the_definition_with_an_archive():
    rng = random.Random(3)
    dims, k = 3, 4
    a = nb.NoveltyArchive(dims, 50)
    archive = []
    for _ in range(3):
        rows = [[rng.uniform(-2, 2) for _ in range(dims)] for _ in range(12)]
        flat = [v for r in rows for v in r]
        s = a.score(flat, k)
        assert s.tolist() == pytest.approx(novelty_by_definition(rows, archive, k), rel=1e-13, abs=1e-13)
        a.add(np.array(flat), s, 3)
        best = sorted(range(12), key=lambda i: (-s[i], i))[:3]
        archive += [rows[i] for i in best]
        assert [a.entry(i).tolist() for i in range(a.size)] == archive


def test_blend():
    assert nb.novelty_blend([1.0, 2.0, 3.0], [0.0, 10.0, 5.0], 0.25, 0.1).tolist() == pytest.approx([0.1, 0.725, 0.975])
    assert nb.novelty_blend([2.0, 2.0], [4.0, 4.0], 0.5, 0.01).tolist() == [0.01, 0.01]   # all equal: 0 + base
    assert nb.novelty_blend([0.0, 1.0], [1.0, 0.0], 1.0, 0.0).tolist() == [1.0, 0.0]      # novelty alone
    assert nb.novelty_blend([], [], 0.5, 0.0).tolist() == []
    rng = random.Random(5)
    f = [rng.uniform(0, 9) for _ in range(20)]
    n = [rng.uniform(0, 3) for _ in range(20)]
    assert nb.novelty_blend(f, n, 0.3, 0.001).tolist() == pytest.approx(blend_by_definition(f, n, 0.3, 0.001), rel=1e-14)


def test_json_round_trip():
    a = nb.NoveltyArchive(2, 3)
    a.add([0.1, 1.0 / 3.0, -2.5e-300, 7.0], [1.0, 2.0], 2)
    text = a.to_json()
    b = nb.NoveltyArchive.from_json(text)
    assert (b.dims, b.capacity, b.size) == (2, 3, 2)
    assert [b.entry(i).tolist() for i in range(2)] == [[-2.5e-300, 7.0], [0.1, 1.0 / 3.0]]   # the same bits
    assert b.to_json() == text
    assert nb.NoveltyArchive.from_json(nb.NoveltyArchive(4, 0).to_json()).capacity == 0
    assert repr(b) == "<NoveltyArchive: 2 of 3 behaviours of 2 values>"


def test_bad_input_raises_and_leaves_the_archive_unchanged():
    a = nb.NoveltyArchive(2, 4)
    a.add(THREE, [3.0, 2.0, 1.0], 1)
    before = a.to_json()
    cases = [
        (lambda: a.entry(1), "index 1 outside [0, 1)"),
        (lambda: a.entry(-1), "index -1"),
        (lambda: a.score([1.0, 2.0, 3.0, 4.0, 5.0], 1), "5 behaviour values given, not a multiple of the archive's dims 2"),
        (lambda: a.score(THREE, 0), "k = 0"),
        (lambda: a.score(THREE, 257), "k = 257"),
        (lambda: a.score([0.0, math.nan], 1), "not finite"),
        (lambda: a.add([1.0, 2.0, 3.0], [1.0], 1), "3 behaviour values given, not a multiple of the archive's dims 2"),
        (lambda: a.add(THREE, [1.0, 2.0], 1), "2 novelty values given for 3 behaviours"),
        (lambda: a.add(THREE, [1.0, 2.0, 3.0], 4), "count 4"),
        (lambda: a.add(THREE, [1.0, 2.0, 3.0], -1), "count -1"),
        (lambda: a.add([0.0, 0.0, 1.0, math.inf], [1.0, 2.0], 1), "behaviour 1, value 1 is not finite (inf)"),
        (lambda: a.add(THREE, [1.0, math.nan, 3.0], 1), "novelty 1 is not finite"),
        (lambda: nb.NoveltyArchive(0, 4), "dims 0"),
        (lambda: nb.NoveltyArchive(2, -1), "capacity -1"),
        (lambda: nb.NoveltyArchive.from_json(None), "None"),
        (lambda: nb.novelty_blend([1.0, 2.0, 3.0], [1.0, 2.0], 0.5, 0.0), "3 fitness values and 2 novelty values"),
        (lambda: nb.novelty_blend([1.0], [1.0], 1.5, 0.0), "weight 1.5"),
        (lambda: nb.novelty_blend([1.0], [1.0], 0.5, -1.0), "base -1"),
        (lambda: nb.novelty_blend([1.0, math.nan], [1.0, 2.0], 0.5, 0.0), "individual 1"),
    ]
    for call, text in cases:
        with pytest.raises(nb.InvalidArgError) as e:
            call()
        assert text in str(e.value), str(e.value)
        assert a.to_json() == before
    with pytest.raises(nb.SchemaError, match='"archive" holds 2 behaviours, above its "capacity" 1'):
        nb.NoveltyArchive.from_json('{"dims": 2, "capacity": 1, "archive": [[1, 2], [3, 4]]}')
    with pytest.raises(nb.SchemaError, match=r"archive\[0\] must be an array of 2 numbers"):
        nb.NoveltyArchive.from_json('{"dims": 2, "capacity": 1, "archive": [[1, 2, 3]]}')
    with pytest.raises(nb.ParseError):
        nb.NoveltyArchive.from_json("{")
    for call in (lambda: a.score(None, 1), lambda: a.add(None, [1.0], 1), lambda: a.add(THREE, None, 1),
                 lambda: nb.novelty_blend(None, [1.0], 0.5, 0.0), lambda: nb.novelty_blend([1.0], None, 0.5, 0.0),
                 lambda: a.score([[0.0, 0.0], [1.0, 1.0]], 1)):
        with pytest.raises((TypeError, ValueError)):
            call()
        assert a.to_json() == before


def test_freed_exactly_once():
    gc.collect()
    base = nb.live_objects()
    a = nb.NoveltyArchive(2, 4)
    b = nb.NoveltyArchive.from_json(a.to_json())
    assert nb.live_objects() == base + 2
    with pytest.raises(nb.ParseError):
        nb.NoveltyArchive.from_json("[")
    del a, b
    gc.collect()
    assert nb.live_objects() == base
