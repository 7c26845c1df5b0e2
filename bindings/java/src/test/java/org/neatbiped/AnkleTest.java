package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import org.junit.jupiter.api.Test;

/** Ankles under the networks (issue 13, trial.ankle_outputs) from Java: a 6-output controller stepped
 *  beside a Trial with ankle_outputs 1 gives the trial's 7 targets and 4 ankle targets to the bit; the
 *  shapes must match; Biped.setAnkleTargets moves the ankles and refuses NaN, naming the target. */
class AnkleTest {
    @Test
    void outputsFor() {
        assertEquals(4, NeatBiped.controllerOutputsFor(0));
        assertEquals(6, NeatBiped.controllerOutputsFor(1));
        assertEquals(6, NeatBiped.NB_CONTROLLER_MAX_OUTPUTS);
        assertEquals(4, NeatBiped.NB_BIPED_ANKLE_TARGETS);
        NeatBipedException e = assertThrows(NeatBipedException.class, () -> NeatBiped.controllerOutputsFor(2));
        assertTrue(e.getMessage().contains("ankles = 2"), e.getMessage());
    }

    @Test
    void stateStepsAsTheTrial() {
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.controllerOutputsFor(1));
             Genome g = Genome.minimal(cfg, 3); Controller c = new Controller(g);
             Morphology m = Morphology.fromName("male-p50"); ControllerScales sc = ControllerScales.forMorph(m);
             ControllerState st = new ControllerState(c, sc); TrialConfig tc = new TrialConfig()) {
            assertEquals(6, c.numOutputs());
            tc.setAnkleOutputs(1);
            tc.setFallOnTouch(0);
            double[] s = new double[NeatBiped.NB_SENSOR_COUNT], a = new double[7], b = new double[7];
            double[] x = new double[4], y = new double[4];
            int moved = 0, ticks = 0;
            try (Trial t = new Trial(g, m, tc, 1.0); Biped view = t.biped()) {
                for (int k = 0; k < 40; k++, ticks++) {
                    view.sensors(s);
                    st.step(s, a);
                    boolean done = t.tick() != 0;
                    t.targets(b);
                    assertArrayEquals(b, a, 0.0, "tick " + k);
                    st.ankleTargets(x);
                    t.ankleTargets(y);
                    assertArrayEquals(y, x, 0.0, "tick " + k);
                    for (double v : x) if (Math.abs(v - 0.5) > 0.02) moved++;
                    if (done) break;   /* the trial has ended (a fall): its targets stay */
                }
            }
            assertTrue(ticks >= 5, "ticks " + ticks);
            assertTrue(moved > ticks, "ankle targets off 0.5: " + moved + " in " + ticks + " ticks");
            tc.setAnkleOutputs(0);
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> new Trial(g, m, tc, 0.0));
            assertTrue(e.getMessage().contains("6 outputs and the trial's ankle_outputs is 0"), e.getMessage());
        }
    }

    @Test
    void bipedAnkleTargets() {
        try (Morphology m = Morphology.fromName("male-p50"); BipedConfig bc = new BipedConfig(); Biped b = new Biped(m, bc)) {
            b.setHarness(1.0);
            NeatBipedException e = assertThrows(NeatBipedException.class,
                                                () -> b.setAnkleTargets(new double[] {0.5, Double.NaN, 0.5, 0.5}));
            assertTrue(e.getMessage().contains("ankle_r_coronal"), e.getMessage());
            b.setAnkleTargets(new double[] {0.9, 0.5, 0.5, 0.1});
            b.step(150);
            double[] ang = new double[Dof.NB_DOF_COUNT];
            b.jointAngles(ang);
            assertTrue(ang[Dof.NB_DOF_ANKLE_R_SAGITTAL] > 0.5, "" + ang[Dof.NB_DOF_ANKLE_R_SAGITTAL]);
            assertTrue(ang[Dof.NB_DOF_ANKLE_L_CORONAL] < -0.15, "" + ang[Dof.NB_DOF_ANKLE_L_CORONAL]);
        }
    }
}
