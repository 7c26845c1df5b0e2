package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.neatbiped.examples.*;

/** The five scenarios of issue 15, each through its example in examples/java/, against C. */
class ScenariosTest {
    @ParameterizedTest
    @ValueSource(strings = {"male-p50", "female-p5"})
    void replayedChampionWalksAsFarAsInC(String name) throws Exception {
        String path = Env.data("champions/v6/" + name + ".json");
        try (TrialResult r = ReplayChampion.replay(path)) {
            String[] ref = Env.run("nbref", "replay", path).split(" ");
            assertEquals(Double.doubleToRawLongBits(Double.parseDouble(ref[0])), Double.doubleToRawLongBits(r.getDistanceM()),
                         "distance " + r.getDistanceM() + " vs C " + ref[0]);
            assertEquals(Double.parseDouble(ref[1]), r.getFitness());
            assertEquals(Integer.parseInt(ref[2]), r.getTicks());
            // the centre of mass's path: a point a second while the trial ran, NaN past it
            assertEquals((int) Math.floor(r.getDurationS() + 1e-9), r.getPathSamples());
            assertTrue(r.pathX(r.getPathSamples() - 1) > 0.5 * r.getDistanceM(), "path ends at " + r.pathX(r.getPathSamples() - 1));
            assertTrue(Double.isNaN(r.pathX(r.getPathSamples())) && Double.isNaN(r.pathY(-1)));
            try (ChampionDocument doc = ChampionDocument.load(path); ChampionResult rec = doc.result()) {
                assertEquals(rec.getDistanceM(), r.getDistanceM(), 0.0, "the distance the file records");
            }
            // and build/bin/replay --json's figure (printed to 4 significant digits)
            Matcher m = Pattern.compile("\"distance_m\":([-0-9.e+]+)").matcher(Env.run("replay", path, "--json"));
            assertTrue(m.find());
            assertEquals(m.group(1), String.format("%.4g", r.getDistanceM()).replaceAll("\\.?0+$", ""));
        }
    }

    @Test
    void xorEvolvesAsTheCProgram() throws Exception {
        int seed = 3;
        int[] r = EvolveXor.evolve(Env.data("configs/xor.json"), seed, 300);
        assertNotNull(r, "XOR not solved in 300 generations");
        String c = Env.run("xor", "--seed", String.valueOf(seed), "--json");
        assertTrue(c.contains("\"solved\":true"), c);
        assertTrue(c.contains("\"generations\":" + r[0] + ","), c + " vs Java generations " + r[0]);
        assertTrue(c.contains("\"nodes\":" + r[1] + ",\"conns\":" + r[2] + ","), c + " vs Java " + r[1] + " nodes " + r[2] + " conns");
    }

    @Test
    void badAndTruncatedFilesNameTheFileAndField(@TempDir Path dir) throws Exception {
        String good = Files.readString(Path.of(Env.data("champions/v6/male-p50.json")));
        Path trunc = dir.resolve("truncated.json");
        Files.writeString(trunc, good.substring(0, good.length() / 2));
        NeatBipedException e = BadFile.loadError(trunc.toString());
        assertNotNull(e);
        assertEquals("NB_ERR_PARSE", e.statusName());
        assertEquals(Status.NB_ERR_PARSE, e.status());
        assertTrue(e.getMessage().contains(trunc.toString()) && e.getMessage().contains("truncated"), e.getMessage());

        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, good.replace("\"trial\": {\"duration_s\":15,", "\"trial\": {\"duration_s\":\"fifteen\","));
        e = BadFile.loadError(bad.toString());
        assertNotNull(e);
        assertEquals("NB_ERR_SCHEMA", e.statusName());
        assertTrue(e.detail().contains(bad.toString()) && e.detail().contains("duration_s") && e.detail().contains("trial"), e.getMessage());

        e = BadFile.loadError(dir.resolve("missing.json").toString());
        assertEquals("NB_ERR_IO", e.statusName());
        assertTrue(e.getMessage().contains("missing.json"), e.getMessage());
    }

    @ParameterizedTest
    @ValueSource(strings = {"female-p50", "male-p95"})
    void controllerInAHostLoopMatchesC(String name) throws Exception {
        String path = Env.data("champions/v6/" + name + ".json");
        hostLoopMatchesC(path);
    }

    /** ControllerLoop over 10,000 ticks of the champion at path gives nbref ctrl's outputs (hash of all
     *  70,000 and the last 7 targets, exactly); returns the hash. */
    static String hostLoopMatchesC(String path) throws Exception {
        double[] last = new double[7];
        long h = ControllerLoop.run(path, 10000, 7, last);
        String[] ref = Env.run("nbref", "ctrl", path, "10000", "7").split(" ");
        assertEquals(ref[0], Long.toUnsignedString(h), "hash of the 70,000 outputs");
        for (int i = 0; i < 7; i++) assertEquals(Double.parseDouble(ref[i + 1]), last[i], 0.0, "target " + i);
        return ref[0];
    }

    @Test
    void tenThousandObjectsClosedOrDroppedLeaveMemoryFlat() throws Exception {
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m)) {
            int base = Env.quiesce();
            GcStress.round(10000, true, cfg, sc);                     // closed: freed at once
            assertEquals(base, NeatBiped.liveObjects());
            GcStress.round(10000, false, cfg, sc);                    // dropped: the Cleaner frees them
            assertEquals(base, GcStress.settle(base), "handles the Cleaner did not free");
            GcStress.round(10000, false, cfg, sc);                    // the C heap's high-water mark of a dropped round
            GcStress.settle(base);
            long rss1 = GcStress.rssKb();
            for (int r = 0; r < 4; r++) { GcStress.round(10000, r % 2 == 0, cfg, sc); GcStress.settle(base); }
            long rss2 = GcStress.rssKb();
            assertEquals(base, NeatBiped.liveObjects());
            if (System.getenv("NB_SANITIZED") == null)    // ASan's quarantine keeps freed memory resident
                assertTrue(rss2 - rss1 < 32 * 1024, "resident memory grew by " + (rss2 - rss1) + " kB over 40,000 more rounds");
        }
    }
}
