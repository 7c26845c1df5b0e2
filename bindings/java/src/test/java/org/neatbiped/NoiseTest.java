package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import org.junit.jupiter.api.Test;

/** Session 16's recorded settings from Java: trial.output_noise (and sensor_noise's field) (motor noise on every target a trial sends,
 *  seeded by pushSeed): default 0, refused outside [0, 0.2] naming the field, in the JSON; a trial under it
 *  repeats to the bit and differs from one without it; with pushTrials and no pushes the fitness is the
 *  mean of the seeds' trials. */
class NoiseTest {
    @Test
    void field() {
        try (TrialConfig tc = new TrialConfig()) {
            assertEquals(0.0, tc.getOutputNoise());
            tc.setOutputNoise(0.02);
            tc.validate();
            assertTrue(tc.toJson().contains("\"output_noise\":0.02"), tc.toJson());
            tc.setOutputNoise(0.3);
            NeatBipedException e = assertThrows(NeatBipedException.class, tc::validate);
            assertTrue(e.getMessage().contains("output_noise"), e.getMessage());
            tc.setOutputNoise(0.0);
            assertEquals(0.0, tc.getSensorNoise());
            tc.setSensorNoise(0.3);
            e = assertThrows(NeatBipedException.class, tc::validate);
            assertTrue(e.getMessage().contains("sensor_noise"), e.getMessage());
        }
    }

    @Test
    void trials() {
        try (ChampionDocument doc = ChampionDocument.load(Env.data("runs/rs-male-p50-s1/champion.json"));
             TrialConfig tc = doc.trial(); Genome g = doc.genome(); Morphology m = Morphology.fromName("male-p50")) {
            assertEquals(0.0, tc.getOutputNoise());
            tc.setPushDvMps(0.0);
            tc.setPushTrials(1);
            tc.setPushReseed(0);
            double quiet, a, b;
            double[] fit = new double[3];
            try (TrialResult r = NeatBiped.runTrial(g, m, tc, 0.0)) { quiet = r.getDistanceM(); }
            tc.setOutputNoise(0.02);
            try (TrialResult r = NeatBiped.runTrial(g, m, tc, 0.0)) { a = r.getDistanceM(); fit[0] = r.getFitness(); }
            try (TrialResult r = NeatBiped.runTrial(g, m, tc, 0.0)) { b = r.getDistanceM(); }
            assertEquals(a, b);
            assertNotEquals(quiet, a);
            for (int s = 2; s <= 3; s++) {
                tc.setPushSeed(s);
                try (TrialResult r = NeatBiped.runTrial(g, m, tc, 0.0)) { fit[s - 1] = r.getFitness(); }
            }
            tc.setPushSeed(1);
            tc.setPushTrials(3);
            try (TrialResult r = NeatBiped.runTrial(g, m, tc, 0.0)) {
                assertEquals((fit[0] + fit[1] + fit[2]) / 3, r.getFitness());
                assertEquals(a, r.getDistanceM());
            }
        }
    }
}
