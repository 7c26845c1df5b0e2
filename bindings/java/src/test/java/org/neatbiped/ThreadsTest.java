package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.Test;

/** Java threads really run at once (no GIL): a Population's genome views evaluated on a pool give
 *  the serial results (set_fitness from the pool threads too), and a view used after advance() fails
 *  with NB_ERR_STATE, not a crash. */
class ThreadsTest {
    @Test
    void viewsEvaluatedInParallelMatchTheSerialRun() throws Exception {
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             Morphology body = Morphology.fromName("female-p50"); TrialConfig tc = new TrialConfig()) {
            cfg.setPopSize(8);
            tc.setDurationS(0.7);
            try (Population pop = new Population(cfg, 4)) {
                double[] serial = new double[pop.size()];
                for (int i = 0; i < pop.size(); i++)
                    try (Genome g = pop.genome(i); TrialResult r = NeatBiped.runTrial(g, body, tc, 0.5)) { serial[i] = r.getFitness(); }
                ExecutorService ex = Executors.newFixedThreadPool(2);
                try {
                    List<Future<Double>> fs = new ArrayList<>();
                    for (int i = 0; i < pop.size(); i++) {
                        final int k = i;
                        fs.add(ex.submit(() -> {
                            try (Genome g = pop.genome(k); TrialResult r = NeatBiped.runTrial(g, body, tc, 0.5)) {
                                pop.setFitness(k, r.getFitness());
                                return r.getFitness();
                            }
                        }));
                    }
                    for (int i = 0; i < pop.size(); i++) assertEquals(serial[i], fs.get(i).get(), 0.0, "individual " + i);
                } finally {
                    ex.shutdown();
                }
                Genome view = pop.genome(0);
                pop.advance();
                NeatBipedException e = assertThrows(NeatBipedException.class, view::numNodes);   // stale after advance
                assertEquals("NB_ERR_STATE", e.statusName());
                view.close();
            }
        }
    }
}
