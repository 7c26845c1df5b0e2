package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

/** NoveltyArchive and noveltyBlendInto (novelty.h): hand-computable values of the C definition, the
 *  ring, the JSON round trip, and bad input throwing with the archive unchanged. */
class NoveltyTest {
    /** (0, 0), (3, 4), (6, 8): 5 apart in a row. */
    static final double[] THREE = {0, 0, 3, 4, 6, 8};

    static double[] score(NoveltyArchive a, double[] behaviours, int k) {
        double[] out = new double[behaviours.length / a.dims()];
        a.scoreInto(behaviours, k, out);
        return out;
    }

    static double[] entry(NoveltyArchive a, int i) {
        double[] out = new double[a.dims()];
        a.entryInto(i, out);
        return out;
    }

    static NeatBipedException invalid(Executable call, String text) {
        NeatBipedException e = assertThrows(NeatBipedException.class, call);
        assertEquals("NB_ERR_INVALID_ARG", e.statusName());
        assertEquals(Status.NB_ERR_INVALID_ARG, e.status());
        assertTrue(e.detail().contains(text), e.getMessage());
        return e;
    }

    @Test
    void scoreAndAddByTheDefinition() {
        try (NoveltyArchive a = new NoveltyArchive(2, 10)) {
            assertEquals(2, a.dims());
            assertEquals(10, a.capacity());
            assertEquals(0, a.size());
            assertArrayEquals(new double[] {5, 5, 5}, score(a, THREE, 1));
            assertArrayEquals(new double[] {7.5, 5, 7.5}, score(a, THREE, 2));
            assertArrayEquals(new double[] {0}, score(a, new double[] {1, 2}, 1));   // no neighbour
            assertArrayEquals(new double[0], score(a, new double[0], 1));
            assertEquals(0, a.size());

            a.add(THREE, score(a, THREE, 1), 1);                     // equal novelties: the lowest index
            assertEquals(1, a.size());
            assertArrayEquals(new double[] {0, 0}, entry(a, 0));
            assertArrayEquals(new double[] {0, 5, 5}, score(a, THREE, 1));
            assertArrayEquals(new double[] {2.5, 5, 7.5}, score(a, THREE, 2));
            a.add(THREE, new double[] {1, 3, 3}, 2);                 // the two most novel, index 1 first
            assertArrayEquals(new double[] {3, 4}, entry(a, 1));
            assertArrayEquals(new double[] {6, 8}, entry(a, 2));
        }
        try (NoveltyArchive ring = new NoveltyArchive(1, 2)) {      // full: the oldest goes
            for (double v : new double[] {1, 2, 3}) ring.add(new double[] {v}, new double[] {0}, 1);
            assertEquals(2, ring.size());
            assertArrayEquals(new double[] {2}, entry(ring, 0));
            assertArrayEquals(new double[] {3}, entry(ring, 1));
        }
    }

    @Test
    void blend() {
        double[] out = new double[3];
        NeatBiped.noveltyBlendInto(new double[] {1, 2, 3}, new double[] {0, 10, 5}, 0.25, 0.1, out);
        assertArrayEquals(new double[] {0.1, 0.725, 0.975}, out, 1e-15);
        double[] two = new double[2];
        NeatBiped.noveltyBlendInto(new double[] {2, 2}, new double[] {4, 4}, 0.5, 0.01, two);   // all equal: base
        assertArrayEquals(new double[] {0.01, 0.01}, two);
        NeatBiped.noveltyBlendInto(new double[] {0, 1}, new double[] {1, 0}, 1.0, 0.0, two);    // novelty alone
        assertArrayEquals(new double[] {1, 0}, two);
    }

    @Test
    void jsonRoundTrip() {
        try (NoveltyArchive a = new NoveltyArchive(2, 3)) {
            a.add(new double[] {0.1, 1.0 / 3.0, -2.5e-300, 7}, new double[] {1, 2}, 2);
            String text = a.toJson();
            try (NoveltyArchive b = NoveltyArchive.fromJson(text)) {
                assertEquals(2, b.dims());
                assertEquals(3, b.capacity());
                assertEquals(2, b.size());
                assertArrayEquals(new double[] {-2.5e-300, 7}, entry(b, 0));      // the same bits
                assertArrayEquals(new double[] {0.1, 1.0 / 3.0}, entry(b, 1));
                assertEquals(text, b.toJson());
            }
        }
    }

    @Test
    void badInputThrowsAndLeavesTheArchiveUnchanged() throws Throwable {
        int base = Env.quiesce();
        NoveltyArchive a = new NoveltyArchive(2, 4);
        a.add(THREE, new double[] {3, 2, 1}, 1);
        String before = a.toJson();
        Executable[] checks = {
            () -> invalid(() -> entry(a, 1), "index 1 outside [0, 1)"),
            () -> invalid(() -> entry(a, -1), "index -1"),
            () -> invalid(() -> a.entryInto(0, new double[3]), "3 values given, 2 needed"),
            () -> invalid(() -> a.scoreInto(new double[5], 1, new double[2]),
                          "5 behaviour values given, not a multiple of the archive's dims 2"),
            () -> invalid(() -> a.scoreInto(THREE, 1, new double[2]), "2 values given, 3 needed"),
            () -> invalid(() -> score(a, THREE, 0), "k = 0"),
            () -> invalid(() -> score(a, new double[] {0, Double.NaN}, 1), "not finite"),
            () -> invalid(() -> a.add(new double[3], new double[1], 1), "3 behaviour values given, not a multiple"),
            () -> invalid(() -> a.add(THREE, new double[2], 1), "2 novelty values given for 3 behaviours"),
            () -> invalid(() -> a.add(THREE, new double[3], 4), "count 4"),
            () -> invalid(() -> a.add(new double[] {0, 0, 1, Double.POSITIVE_INFINITY}, new double[2], 1),
                          "behaviour 1, value 1 is not finite (inf)"),
            () -> invalid(() -> a.add(THREE, new double[] {1, Double.NaN, 3}, 1), "novelty 1 is not finite"),
            () -> invalid(() -> new NoveltyArchive(0, 4), "dims 0"),
            () -> invalid(() -> NoveltyArchive.fromJson(null), "NoveltyArchive.from_json"),
            () -> invalid(() -> NeatBiped.noveltyBlendInto(new double[3], new double[2], 0.5, 0, new double[3]),
                          "3 fitness values and 2 novelty values"),
            () -> invalid(() -> NeatBiped.noveltyBlendInto(new double[1], new double[1], 1.5, 0, new double[1]), "weight 1.5"),
            () -> assertThrows(NullPointerException.class, () -> a.scoreInto(null, 1, new double[0])),
            () -> assertThrows(NullPointerException.class, () -> a.add(THREE, null, 1)),
            () -> assertThrows(NullPointerException.class, () -> NeatBiped.noveltyBlendInto(null, new double[0], 0.5, 0, new double[0])),
        };
        for (Executable c : checks) {
            c.execute();
            assertEquals(before, a.toJson());
        }
        NeatBipedException e = assertThrows(NeatBipedException.class,
            () -> NoveltyArchive.fromJson("{\"dims\": 2, \"capacity\": 1, \"archive\": [[1, 2], [3, 4]]}"));
        assertEquals("NB_ERR_SCHEMA", e.statusName());
        assertTrue(e.detail().contains("\"archive\" holds 2 behaviours, above its \"capacity\" 1"), e.getMessage());
        assertEquals("NB_ERR_PARSE", assertThrows(NeatBipedException.class, () -> NoveltyArchive.fromJson("{")).statusName());

        assertEquals(base + 1, NeatBiped.liveObjects());
        a.close();
        a.close();
        assertEquals(base, NeatBiped.liveObjects());
        assertThrows(IllegalStateException.class, a::size);
    }
}
