package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.neatbiped.examples.ControllerLoop;

/** The controller's clock (issue 13) from Java: a 13-input champion's controller with its recorded
 *  clock (and phase resetting) steps as C's (tests/bindings/nbref.c), and setClock / setClockReset
 *  refuse an 11-input controller. */
class ClockTest {
    @Test
    void clockedControllerInAHostLoopMatchesC(@TempDir Path dir) throws Exception {
        String path = dir.resolve("clock.json").toString();
        Env.run("nbref", "clockchamp", path);           // 13 inputs, trial clock_hz 0.9, output_tau_s 0.1
        try (ChampionDocument doc = ChampionDocument.load(path); Genome g = doc.genome(); Controller c = new Controller(g);
             TrialConfig tc = doc.trial()) {
            assertEquals(13, c.numInputs());
            assertEquals(0.9, tc.getClockHz(), 0.0);
        }
        ScenariosTest.hostLoopMatchesC(path);
    }

    @Test
    void resetClockControllerInAHostLoopMatchesC(@TempDir Path dir) throws Exception {
        String path = dir.resolve("reset.json").toString(), free = dir.resolve("free.json").toString();
        Env.run("nbref", "clockchamp", path, "1");      // the same genome, trial clock_reset 1
        Env.run("nbref", "clockchamp", free, "0");
        try (ChampionDocument doc = ChampionDocument.load(path); TrialConfig tc = doc.trial()) {
            assertEquals(1, tc.getClockReset());
        }
        String ref = ScenariosTest.hostLoopMatchesC(path);
        double[] last = new double[7];
        assertNotEquals(Long.toUnsignedString(ControllerLoop.run(free, 10000, 7, last)), ref, "the reset changes the outputs");
    }

    @Test
    void setClockResetRefusesAnElevenInputControllerAndBadValues() {
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             NeatConfig cfg13 = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS + NeatBiped.NB_CONTROLLER_NUM_CLOCK_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             Genome g = Genome.minimal(cfg, 1); Controller c = new Controller(g);
             Genome g13 = Genome.minimal(cfg13, 1); Controller c13 = new Controller(g13);
             Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m);
             ControllerState st = new ControllerState(c, sc); ControllerState st13 = new ControllerState(c13, sc)) {
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> st.setClockReset(1));
            assertEquals("NB_ERR_INVALID_ARG", e.statusName());
            assertTrue(e.getMessage().contains("11 inputs"), e.getMessage());
            st.setClockReset(0);                              // a free clock: allowed on any controller
            e = assertThrows(NeatBipedException.class, () -> st13.setClockReset(2));
            assertTrue(e.getMessage().contains("on = 2"), e.getMessage());
            st13.setClock(0.9, 0.07);
            st13.setClockReset(1);
            st13.step(new double[16], new double[7]);
        }
    }

    @Test
    void setClockRefusesAnElevenInputController() {
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             Genome g = Genome.minimal(cfg, 1); Controller c = new Controller(g);
             Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m);
             ControllerState st = new ControllerState(c, sc)) {
            assertEquals(11, c.numInputs());
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> st.setClock(0.9, 0.07));
            assertEquals("NB_ERR_INVALID_ARG", e.statusName());
            assertTrue(e.getMessage().contains("11 inputs"), e.getMessage());
            st.setClock(0.0, 0.07);                           // no clock: allowed on any controller
            st.step(new double[16], new double[7]);
        }
    }

    @Test
    void setClockChecksItsRanges() {
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS + NeatBiped.NB_CONTROLLER_NUM_CLOCK_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             Genome g = Genome.minimal(cfg, 1); Controller c = new Controller(g);
             Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m);
             ControllerState st = new ControllerState(c, sc)) {
            assertEquals(13, c.numInputs());
            st.setClock(0.9, 0.07);
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> st.setClock(11.0, 0.07));
            assertTrue(e.getMessage().contains("out of range"), e.getMessage());
            e = assertThrows(NeatBipedException.class, () -> st.setClock(0.9, 0.0));
            assertTrue(e.getMessage().contains("period_s"), e.getMessage());
        }
    }
}
