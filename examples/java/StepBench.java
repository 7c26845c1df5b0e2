package org.neatbiped.examples;

import org.neatbiped.*;

/** make bench: ns per ControllerState.step through Java (caller's arrays), the best of 5 runs of 200,000. */
public final class StepBench {
    private StepBench() {}

    public static void main(String[] args) {
        try (ChampionDocument doc = ChampionDocument.load(args[0]); Genome g = doc.genome();
             Morphology body = Morphology.fromName(doc.morphName()); TrialConfig tc = doc.trial();
             ControllerScales sc = ControllerScales.forMorph(body); Controller c = new Controller(g);
             ControllerState st = new ControllerState(c, sc)) {
            st.setFilter(tc.getOutputTauS(), tc.getControlPeriodS());
            st.setClock(tc.getClockHz(), tc.getControlPeriodS());   // a 13-input genome's clock (0: none)
            st.setClockReset(tc.getClockReset());                   // foot strikes restart it (0: a free clock)
            double[] s = new double[16], out = new double[7];
            ControllerLoop.sensors(new long[] {1}, s);
            int n = 200000;
            for (int i = 0; i < n; i++) st.step(s, out);   // warm-up (JIT)
            double best = Double.MAX_VALUE;
            for (int rep = 0; rep < 5; rep++) {
                long t0 = System.nanoTime();
                for (int i = 0; i < n; i++) st.step(s, out);
                best = Math.min(best, (System.nanoTime() - t0) / (double) n);
            }
            System.out.printf("%.1f%n", best);
        }
    }
}
