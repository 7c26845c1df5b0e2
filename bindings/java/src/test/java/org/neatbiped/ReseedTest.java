package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import org.junit.jupiter.api.Test;

/** Session 15's recorded settings from Java: trial.push_reseed with TrialConfig.forGeneration (each
 *  generation's own pushes, seed pushSeed + g * pushTrials, a copy; refused without pushes or for a
 *  negative generation, naming the field) and biped.ankle_offset_range (default 1, refused outside (0, 1]). */
class ReseedTest {
    @Test
    void forGeneration() {
        try (TrialConfig tc = new TrialConfig()) {
            assertEquals(0, tc.getPushReseed());
            tc.setPushDvMps(0.01);
            tc.setPushSeed(7);
            tc.setPushTrials(3);
            try (TrialConfig same = tc.forGeneration(5)) { assertEquals(7, same.getPushSeed()); }
            tc.setPushReseed(1);
            try (TrialConfig g5 = tc.forGeneration(5)) {
                assertEquals(22, g5.getPushSeed());
                assertEquals(1, g5.getPushReseed());
            }
            assertEquals(7, tc.getPushSeed());   /* a copy */
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> tc.forGeneration(-1));
            assertTrue(e.getMessage().contains("generation -1"), e.getMessage());
            tc.setPushDvMps(0.0);
            e = assertThrows(NeatBipedException.class, () -> tc.forGeneration(0));
            assertTrue(e.getMessage().contains("push_reseed = 1"), e.getMessage());
        }
    }

    /** Session 17: trial.judge_trials and judge_candidates; forJudge is a copy with pushTrials judgeTrials. */
    @Test
    void forJudge() {
        try (TrialConfig tc = new TrialConfig()) {
            assertEquals(0, tc.getJudgeTrials());
            assertEquals(1, tc.getJudgeCandidates());
            tc.setOutputNoise(0.01);
            tc.setPushTrials(3);
            tc.setJudgeTrials(20);
            tc.setJudgeCandidates(4);
            try (TrialConfig j = tc.forJudge()) {
                assertEquals(20, j.getPushTrials());
                assertEquals(4, j.getJudgeCandidates());
            }
            assertEquals(3, tc.getPushTrials());
            tc.setOutputNoise(0.0);
            NeatBipedException e = assertThrows(NeatBipedException.class, tc::forJudge);
            assertTrue(e.getMessage().contains("judge_trials = 20"), e.getMessage());
        }
    }

    /** Session 17: ChampionResult.getFitness, the fitness a champion was judged by; NaN for a file without it. */
    @Test
    void championJudgedFitness() {
        try (ChampionDocument doc = ChampionDocument.load(Env.data("runs/nz-male-p50-s1/champion.json"));
             ChampionResult r = doc.result()) {
            assertTrue(Double.isNaN(r.getFitness()));
            assertTrue(r.getFitnessInGeneration() > 0);
        }
    }

    @Test
    void ankleOffsetRange() {
        try (TrialConfig tc = new TrialConfig()) {
            assertEquals(1.0, tc.getBiped().getAnkleOffsetRange(), 0.0);
            tc.getBiped().setAnkleOffsetRange(0.5);   /* a view of the trial config's own settings */
            tc.validate();
            assertEquals(0.5, tc.getBiped().getAnkleOffsetRange(), 0.0);
            tc.getBiped().setAnkleOffsetRange(0.0);
            NeatBipedException e = assertThrows(NeatBipedException.class, tc::validate);
            assertTrue(e.getMessage().contains("ankle_offset_range"), e.getMessage());
        }
    }
}
