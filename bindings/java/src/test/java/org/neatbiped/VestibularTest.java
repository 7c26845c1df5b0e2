package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.neatbiped.examples.ControllerLoop;

/** The vestibular sense (issue 13, trial.vestibular) from Java: a 14-input champion's controller (16
 *  with the clock and phase resetting) stepped on 19 sensor values (the waist's roll, pitch and yaw
 *  last) gives C's outputs (tests/bindings/nbref.c), the 16-value form is still accepted (angles 0),
 *  other lengths are refused naming theirs; controllerInputsFor / controllerInputsLayout. */
class VestibularTest {
    @Test
    void vestibularControllerInAHostLoopMatchesC(@TempDir Path dir) throws Exception {
        String plain = dir.resolve("vest.json").toString(), clocked = dir.resolve("vestclock.json").toString();
        Env.run("nbref", "vestchamp", plain);            // 14 inputs, trial vestibular 1
        Env.run("nbref", "vestchamp", clocked, "1");     // 16 inputs, also clock_hz 0.9 and clock_reset 1
        try (ChampionDocument doc = ChampionDocument.load(plain); Genome g = doc.genome(); Controller c = new Controller(g);
             TrialConfig tc = doc.trial()) {
            assertEquals(14, c.numInputs());
            assertEquals(1, tc.getVestibular());
        }
        try (ChampionDocument doc = ChampionDocument.load(clocked); Genome g = doc.genome(); Controller c = new Controller(g);
             TrialConfig tc = doc.trial()) {
            assertEquals(16, c.numInputs());
            assertEquals(1, tc.getClockReset());
        }
        assertNotEquals(ScenariosTest.hostLoopMatchesC(plain), ScenariosTest.hostLoopMatchesC(clocked));
    }

    @Test
    void sixteenValuesStillWorkAndOtherLengthsAreRefused(@TempDir Path dir) throws Exception {
        String path = dir.resolve("vest.json").toString();
        Env.run("nbref", "vestchamp", path);
        try (ChampionDocument doc = ChampionDocument.load(path); Genome g = doc.genome(); Controller c = new Controller(g);
             Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m);
             ControllerState full = new ControllerState(c, sc); ControllerState sixteen = new ControllerState(c, sc);
             ControllerState zeros = new ControllerState(c, sc)) {
            double[] s = new double[NeatBiped.NB_SENSOR_COUNT], a = new double[7], b = new double[7], z = new double[7];
            long[] x = {3};
            int differs = 0;
            for (int k = 0; k < 200; k++) {
                ControllerLoop.sensors(x, s);
                full.step(s, a);
                sixteen.step(Arrays.copyOf(s, NeatBiped.NB_SENSOR_COUNT_NO_ANGLES), b);
                double[] s0 = s.clone();
                s0[16] = s0[17] = s0[18] = 0.0;
                zeros.step(s0, z);
                assertArrayEquals(z, b, 0.0, "tick " + k + ": 16 values are 19 with the angles 0");
                if (!Arrays.equals(a, b)) differs++;
            }
            assertTrue(differs > 150, "the waist's angles changed " + differs + " of 200 ticks");
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> full.step(new double[17], a));
            assertEquals("NB_ERR_INVALID_ARG", e.statusName());
            assertTrue(e.getMessage().contains("17 values given, 19 needed (or 16 without"), e.getMessage());
            e = assertThrows(NeatBipedException.class, () -> full.step(new double[15], a));
            assertTrue(e.getMessage().contains("15 values given"), e.getMessage());
        }
    }

    @Test
    void sensorsAreNineteenValues() {
        assertEquals(19, NeatBiped.NB_SENSOR_COUNT);
        assertEquals(16, NeatBiped.NB_SENSOR_COUNT_NO_ANGLES);
        assertEquals("com_vel_y", NeatBiped.sensorName(15));
        assertEquals("waist_roll", NeatBiped.sensorName(16));
        assertEquals("waist_pitch", NeatBiped.sensorName(17));
        assertEquals("waist_yaw", NeatBiped.sensorName(18));
        assertEquals("?", NeatBiped.sensorName(19));
        try (Morphology m = Morphology.fromName("female-p50"); BipedConfig bc = new BipedConfig(); Biped b = new Biped(m, bc)) {
            double[] s = new double[19];
            Arrays.fill(s, 7.0);
            b.sensors(s);
            assertEquals(0.0, s[16], 0.0);   // standing: no roll, pitch or yaw
            assertEquals(0.0, s[18], 0.0);
            assertTrue(s[13] > 0.5 && s[13] < 2.0, "waist height " + s[13]);
            assertThrows(IllegalArgumentException.class, () -> b.sensors(new double[16]));
        }
    }

    @Test
    void pushChangesTheCentreOfMassVelocity() {
        try (Morphology m = Morphology.fromName("female-p50"); BipedConfig bc = new BipedConfig(); Biped b = new Biped(m, bc);
             BodySpec spec = m.bodySpec()) {
            double[] p = new double[3], v0 = new double[3], v1 = new double[3];
            b.com(p, v0);
            b.push(Segment.NB_SEG_TRUNK, 30.0, -12.0, 0.0);
            b.com(p, v1);
            assertEquals(30.0 / spec.getTotalMass(), v1[0] - v0[0], 1e-12);
            assertEquals(-12.0 / spec.getTotalMass(), v1[1] - v0[1], 1e-12);
            long h = b.stateHash();
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> b.push(8, 1.0, 0.0, 0.0));
            assertTrue(e.getMessage().contains("segment 8"), e.getMessage());
            e = assertThrows(NeatBipedException.class, () -> b.push(Segment.NB_SEG_TRUNK, Double.NaN, 0.0, 0.0));
            assertTrue(e.getMessage().contains("finite"), e.getMessage());
            assertEquals(h, b.stateHash());   // the refused pushes changed nothing
        }
    }

    /** Session 17: trial.gated_inputs' counts; the ungated layout refuses a gated count, naming the gated one. */
    @Test
    void inputsForGated() {
        assertEquals(25, NeatBiped.controllerInputsForGated(1, 0, 1));
        assertEquals(31, NeatBiped.controllerInputsForGated(1, 1, 1));
        assertEquals(16, NeatBiped.controllerInputsForGated(1, 1, 0));
        NeatBipedException e = assertThrows(NeatBipedException.class, () -> NeatBiped.controllerInputsForGated(0, 1, 1));
        assertTrue(e.getMessage().contains("gated = 1"), e.getMessage());
        e = assertThrows(NeatBipedException.class, () -> NeatBiped.controllerInputsLayout(31));
        assertTrue(e.getMessage().contains("31 inputs has gated inputs"), e.getMessage());
        assertArrayEquals(new boolean[] {true, false, true}, NeatBiped.controllerInputsLayoutGated(25));
        assertArrayEquals(new boolean[] {true, true, false}, NeatBiped.controllerInputsLayoutGated(16));
        assertThrows(NeatBipedException.class, () -> NeatBiped.controllerInputsLayoutGated(27));
    }

    @Test
    void inputsForAndLayout() {
        assertEquals(3, NeatBiped.NB_CONTROLLER_NUM_VESTIBULAR_INPUTS);
        assertEquals(16, NeatBiped.NB_CONTROLLER_MAX_INPUTS);
        assertEquals(11, NeatBiped.controllerInputsFor(0, 0));
        assertEquals(13, NeatBiped.controllerInputsFor(1, 0));
        assertEquals(14, NeatBiped.controllerInputsFor(0, 1));
        assertEquals(16, NeatBiped.controllerInputsFor(1, 1));
        assertEquals(new ControllerInputsLayout(false, true), NeatBiped.controllerInputsLayout(14));
        assertEquals(new ControllerInputsLayout(true, true), NeatBiped.controllerInputsLayout(16));
        for (int n : new int[] {11, 13, 14, 16}) assertEquals(n, NeatBiped.controllerInputsLayout(n).numInputs());
        NeatBipedException e = assertThrows(NeatBipedException.class, () -> NeatBiped.controllerInputsFor(2, 0));
        assertEquals("NB_ERR_INVALID_ARG", e.statusName());
        assertTrue(e.getMessage().contains("clock = 2, vestibular = 0"), e.getMessage());
        e = assertThrows(NeatBipedException.class, () -> NeatBiped.controllerInputsLayout(15));
        assertTrue(e.getMessage().endsWith("not 15"), e.getMessage());
    }
}
