package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import org.junit.jupiter.api.Test;

/** Population.fromGenome (nb_pop_create_from_genome): generation 0 is the genome and its weight-mutated copies,
 *  the same seed gives the same run, a genome of the wrong shape is refused with the C library's message. */
class PopulationTest {
    static String afterOneGeneration(NeatConfig cfg, Genome g) {
        try (Population pop = Population.fromGenome(cfg, 3, g)) {
            for (int i = 0; i < pop.size(); i++)
                try (Genome h = pop.genome(i)) { pop.setFitness(i, 1.0 + 0.001 * h.numConns() + 0.0001 * i); }
            pop.advance();
            return pop.toJson();
        }
    }

    @Test
    void fromGenomeKeepsTheGenomeAndMutatesItsCopies() {
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             NeatConfig other = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS + 2, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             Genome g = Genome.minimal(cfg, 7)) {
            cfg.setPopSize(10);
            try (Population pop = Population.fromGenome(cfg, 3, g)) {
                assertEquals(10, pop.size());
                assertEquals(0, pop.generation());
                try (Genome first = pop.genome(0)) {
                    assertEquals(g.contentHash(), first.contentHash());
                    assertEquals(g.toJson(), first.toJson());
                }
                for (int i = 1; i < pop.size(); i++)
                    try (Genome h = pop.genome(i)) {
                        assertEquals(g.numConns(), h.numConns(), "individual " + i);
                        assertNotEquals(g.contentHash(), h.contentHash(), "individual " + i);
                    }
            }
            assertEquals(afterOneGeneration(cfg, g), afterOneGeneration(cfg, g));
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> Population.fromGenome(other, 1, g));
            assertEquals("NB_ERR_INVALID_ARG", e.statusName());
            assertTrue(e.getMessage().contains("the genome has 11 inputs and 4 outputs"), e.getMessage());
        }
    }
}
