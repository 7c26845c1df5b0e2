package org.neatbiped.examples;

import org.neatbiped.*;

/** NEAT on XOR with the fitness computed in Java, evaluated as examples/xor.c does (each pattern
 *  from a reset state, inputs held for 6 cycles, fitness (4 - sum|error|)^2): the same seed gives
 *  build/bin/xor's run. Prints xor --json's generations, nodes and conns.
 *  java -cp neatbiped.jar:. org.neatbiped.examples.EvolveXor data/configs/xor.json 3 */
public final class EvolveXor {
    private EvolveXor() {}

    private static final double[][] X = {{0, 0}, {0, 1}, {1, 0}, {1, 1}};
    private static final double[] Y = {0, 1, 1, 0};

    /** fitness of g; solved[0] set when every pattern is on the right side of 0.5 */
    static double fitness(Genome g, boolean[] solved) {
        double err = 0;
        boolean ok = true;
        double[] out = new double[1];
        try (Network net = new Network(g); NetworkState st = new NetworkState(net)) {
            for (int p = 0; p < 4; p++) {
                st.reset();
                st.runInto(X[p], 6, out);
                err += Math.abs(out[0] - Y[p]);
                ok &= (out[0] > 0.5) == (Y[p] > 0.5);
            }
        }
        solved[0] = ok;
        return (4.0 - err) * (4.0 - err);
    }

    /** {generations to the first solver, its nodes, its conns}, or null if unsolved in maxGens. */
    public static int[] evolve(String configPath, long seed, int maxGens) {
        try (NeatConfig cfg = new NeatConfig(2, 1)) {
            cfg.updateFile(configPath);
            try (Population pop = new Population(cfg, seed)) {
                boolean[] solved = new boolean[1];
                for (int gen = 0; gen < maxGens; gen++) {
                    int[] winner = null;
                    for (int i = 0; i < pop.size(); i++) {
                        try (Genome g = pop.genome(i)) {
                            pop.setFitness(i, fitness(g, solved));
                            if (solved[0] && winner == null) winner = new int[] {gen + 1, g.numNodes(), g.numConns()};
                        }
                    }
                    if (winner != null) return winner;
                    pop.advance();
                }
            }
        }
        return null;
    }

    public static void main(String[] args) {
        long seed = args.length > 1 ? Long.parseLong(args[1]) : 1;
        int[] r = evolve(args.length > 0 ? args[0] : "data/configs/xor.json", seed, 300);
        if (r == null) System.out.printf("{\"seed\":%d,\"solved\":false}%n", seed);
        else System.out.printf("{\"seed\":%d,\"solved\":true,\"generations\":%d,\"nodes\":%d,\"conns\":%d}%n", seed, r[0], r[1], r[2]);
    }
}
