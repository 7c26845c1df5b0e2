package org.neatbiped.examples;

import org.neatbiped.*;

/** Creates and drops objects: closed at once (try-with-resources), or left to the Cleaner.
 *  Prints the live C handles and the process's resident memory after each round.
 *  java -cp neatbiped.jar:. org.neatbiped.examples.GcStress 10000 */
public final class GcStress {
    private GcStress() {}

    /** n rounds of a genome, its controller, a state and a trial config, each round's objects closed or dropped. */
    public static void round(int n, boolean close, NeatConfig cfg, ControllerScales scales) {
        for (int i = 0; i < n; i++) {
            Genome g = Genome.minimal(cfg, i + 1);
            Controller c = new Controller(g);
            ControllerState st = new ControllerState(c, scales);
            TrialConfig tc = new TrialConfig();
            BipedConfig bc = tc.getBiped();         // a child of tc
            if (close) { bc.close(); tc.close(); st.close(); c.close(); g.close(); }
        }
    }

    /** Resident memory of this process, kB (Linux), or -1. */
    public static long rssKb() {
        try {
            for (String l : java.nio.file.Files.readAllLines(java.nio.file.Path.of("/proc/self/status")))
                if (l.startsWith("VmRSS:")) return Long.parseLong(l.replaceAll("[^0-9]", ""));
        } catch (java.io.IOException e) { /* not Linux */ }
        return -1;
    }

    /** Collects until the live handle count is back to base (or 10 s pass); returns the count left. */
    public static int settle(int base) throws InterruptedException {
        for (int k = 0; k < 200 && NeatBiped.liveObjects() > base; k++) { System.gc(); Thread.sleep(50); }
        return NeatBiped.liveObjects();
    }

    public static void main(String[] args) throws InterruptedException {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 10000;
        try (NeatConfig cfg = new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
             Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m)) {
            int base = NeatBiped.liveObjects();
            for (int r = 0; r < 4; r++) {
                round(n, r % 2 == 0, cfg, sc);
                System.out.printf("round %d (%s): live handles %d, rss %d kB%n", r, r % 2 == 0 ? "closed" : "dropped", settle(base) - base, rssKb());
            }
        }
    }
}
