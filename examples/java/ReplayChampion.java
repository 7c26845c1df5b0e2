package org.neatbiped.examples;

import org.neatbiped.*;

/** Loads a champion file and replays its trial (its body, its trial settings, harness off), as build/bin/replay does.
 *  java -cp neatbiped.jar:. org.neatbiped.examples.ReplayChampion data/champions/v6/male-p50.json */
public final class ReplayChampion {
    private ReplayChampion() {}

    /** The trial result of the champion in path. */
    public static TrialResult replay(String path) {
        try (ChampionDocument doc = ChampionDocument.load(path);
             Genome genome = doc.genome();
             Morphology body = Morphology.fromName(doc.morphName() != null ? doc.morphName() : "female-p50");
             TrialConfig trial = doc.trial() != null ? doc.trial() : new TrialConfig()) {
            return NeatBiped.runTrial(genome, body, trial, 0.0);
        }
    }

    public static void main(String[] args) {
        try (TrialResult r = replay(args.length > 0 ? args[0] : "data/champions/v6/male-p50.json")) {
            System.out.printf("distance_m %.17g fitness %.17g ticks %d termination %s%n", r.getDistanceM(), r.getFitness(),
                              r.getTicks(), r.terminationName());
        }
    }
}
