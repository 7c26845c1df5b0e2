package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The run checkpoint (issue 20) through Java: a generation run and advanced from evolve's
 *  DIR/checkpoint.json equals what `evolve --resume` writes, bit for bit. */
class CheckpointTest {
    @TempDir static Path base;
    static Path run, run2;

    @BeforeAll
    static void runs() throws Exception {
        run = base.resolve("run");
        run2 = base.resolve("run2");
        Env.run("evolve", "--pop", "16", "--gens", "2", "--threads", "1", "--quiet", "--out", run.toString());
        Files.createDirectories(run2);
        try (Stream<Path> files = Files.list(run)) {
            for (Path f : (Iterable<Path>) files::iterator) Files.copy(f, run2.resolve(f.getFileName()));
        }
        Env.run("evolve", "--resume", "--gens", "3", "--threads", "1", "--quiet", "--out", run2.toString());
    }

    static String ckpt(Path dir) { return dir.resolve("checkpoint.json").toString(); }

    /** What evolve does for a generation: trials at the schedule's harness, stagnation reset while it changes, advance. */
    static void oneGeneration(Population pop, Morphology morph, TrialConfig trial) {
        int gen = pop.generation();
        double h = NeatBiped.harnessStrength(gen, trial.getHarnessGens());
        double[] fit = new double[pop.size()];
        pop.runTrialsInto(morph, trial, h, 1, fit);
        if (gen > 0 && h != NeatBiped.harnessStrength(gen - 1, trial.getHarnessGens())) pop.resetStagnation();
        pop.advance();
    }

    @Test
    void oneGenerationHereEqualsEvolveResume(@TempDir Path dir) throws Exception {
        try (Checkpoint ck = Checkpoint.load(ckpt(run)); Population pop = ck.population();
             Morphology morph = ck.morphology(); TrialConfig trial = ck.trial();
             Checkpoint ref = Checkpoint.load(ckpt(run2)); Population rpop = ref.population()) {
            assertEquals("female-p50", ck.morphName());
            assertEquals(2, pop.generation());
            oneGeneration(pop, morph, trial);
            assertEquals(3, rpop.generation());
            assertEquals(rpop.generation(), pop.generation());
            assertTrue(rpop.toJson().equals(pop.toJson()), "the population differs from evolve's (bit for bit)");
            assertEquals(Double.doubleToRawLongBits(rpop.bestFitness()), Double.doubleToRawLongBits(pop.bestFitness()));
            Path mine = dir.resolve("mine.json");
            ck.save(mine.toString());
            try (Checkpoint back = Checkpoint.load(mine.toString()); Population bpop = back.population()) {
                assertTrue(rpop.toJson().equals(bpop.toJson()), "what the checkpoint saved differs");
            }
        }
    }

    @Test
    void readsTheRunStateAndRoundTripsTheBytes(@TempDir Path dir) throws Exception {
        String text = Files.readString(Path.of(ckpt(run)));
        try (Checkpoint ck = Checkpoint.load(ckpt(run)); RunState rs = ck.runState(); TrialConfig t = ck.trial()) {
            assertEquals(1L, rs.getSeed());
            assertEquals(2, rs.getGens());
            assertEquals(1, rs.getCheckpointEvery());
            assertEquals(34L, rs.getEvaluations());
            assertEquals(15.0, t.getDurationS());
            assertTrue(ck.command().contains("--pop 16 --gens 2"), ck.command());
            assertTrue(text.strip().equals(ck.toJson().strip()), "to_json differs from the file");
            ck.save(dir.resolve("again.json").toString());
            assertTrue(text.equals(Files.readString(dir.resolve("again.json"))), "saving changed the bytes");
            rs.setGens(0);
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> ck.setRunState(rs));
            assertEquals("NB_ERR_INVALID_ARG", e.statusName());
            assertTrue(e.getMessage().contains("gens"), e.getMessage());
        }
    }

    @Test
    void thePopulationKeepsTheCheckpointAlive() throws Exception {
        int base0 = Env.quiesce();
        Checkpoint ck = Checkpoint.load(ckpt(run));
        Population pop = ck.population();
        Genome g = pop.genome(5);
        String json = pop.toJson();
        ck.close();                                      // the C checkpoint stays for its population view
        assertThrows(IllegalStateException.class, ck::morphName);
        assertTrue(json.equals(pop.toJson()));
        pop.close();                                     // and for the genome view of that view
        assertTrue(g.numNodes() > 0);
        assertEquals(base0 + 3, NeatBiped.liveObjects());
        g.close();                                       // the last child: all three go
        assertEquals(base0, NeatBiped.liveObjects());
    }

    @Test
    void badFilesNameTheFileAndField(@TempDir Path dir) throws Exception {
        String text = Files.readString(Path.of(ckpt(run)));
        Path trunc = dir.resolve("truncated.json");
        Files.writeString(trunc, text.substring(0, text.length() / 2));
        NeatBipedException e = assertThrows(NeatBipedException.class, () -> Checkpoint.load(trunc.toString()));
        assertEquals("NB_ERR_PARSE", e.statusName());
        assertTrue(e.getMessage().contains(trunc.toString()), e.getMessage());
        Path bad = dir.resolve("bad.json");
        assertTrue(text.contains("\"gens\":2,"));
        Files.writeString(bad, text.replace("\"gens\":2,", "\"gens\":\"two\","));
        e = assertThrows(NeatBipedException.class, () -> Checkpoint.load(bad.toString()));
        assertEquals("NB_ERR_SCHEMA", e.statusName());
        assertTrue(e.getMessage().contains(bad.toString()) && e.getMessage().contains("gens"), e.getMessage());
        e = assertThrows(NeatBipedException.class, () -> Checkpoint.load(dir.resolve("missing.json").toString()));
        assertEquals("NB_ERR_IO", e.statusName());
    }
}
