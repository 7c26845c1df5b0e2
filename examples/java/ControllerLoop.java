package org.neatbiped.examples;

import org.neatbiped.*;

/** A champion's controller in a host loop: sensors in, 7 targets out, every tick, into arrays the
 *  host owns (no allocation per tick). The sensors are tests/bindings/nbref.c's pseudo-random
 *  sequence, so the outputs can be compared with C's bit for bit.
 *  java -cp neatbiped.jar:. org.neatbiped.examples.ControllerLoop data/champions/v6/female-p50.json 10000 7 */
public final class ControllerLoop {
    private ControllerLoop() {}

    /** nbref's xorshift64* step. */
    static long next(long[] x) {
        long v = x[0];
        v ^= v >>> 12;
        v ^= v << 25;
        v ^= v >>> 27;
        x[0] = v;
        return v * 2685821657736338717L;
    }

    /** nbref's sensor values of one tick, s.length of them: 16, or 19 with the waist's roll, pitch and yaw
     *  (for a controller with the vestibular sense; each in [-1, 1) rad). */
    public static void sensors(long[] x, double[] s) {
        for (int i = 0; i < s.length; i++) s[i] = (double) (next(x) >>> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0;
        s[7] = s[7] > 0 ? -1.0 : 1.0;
        s[8] = s[8] > 0 ? -1.0 : 1.0;
    }

    /** Steps the champion's controller (its recorded output filter, clock and phase resetting) ticks times; returns the hash of every output (nbref's), last gets the last targets. */
    public static long run(String champion, long ticks, long seed, double[] last) {
        try (ChampionDocument doc = ChampionDocument.load(champion);
             Genome g = doc.genome();
             Morphology body = Morphology.fromName(doc.morphName());
             TrialConfig tc = doc.trial();
             ControllerScales scales = ControllerScales.forMorph(body);
             Controller ctrl = new Controller(g);
             ControllerState st = new ControllerState(ctrl, scales)) {
            st.setFilter(tc.getOutputTauS(), tc.getControlPeriodS());
            st.setClock(tc.getClockHz(), tc.getControlPeriodS());   // a 13- or 16-input genome's clock (0: none)
            st.setClockReset(tc.getClockReset());                   // foot strikes restart it (0: a free clock)
            // 19 sensor values for a genome with the vestibular sense (the waist's angles last), else 16
            double[] s = new double[NeatBiped.controllerInputsLayout(ctrl.numInputs()).vestibular()
                                    ? NeatBiped.NB_SENSOR_COUNT : NeatBiped.NB_SENSOR_COUNT_NO_ANGLES];
            long[] x = {seed};
            long h = 1469598103934665603L;
            for (long k = 0; k < ticks; k++) {
                sensors(x, s);
                st.step(s, last);
                for (int i = 0; i < 7; i++) h = (h ^ Double.doubleToRawLongBits(last[i])) * 1099511628211L;
            }
            return h;
        }
    }

    public static void main(String[] args) {
        double[] last = new double[7];
        long h = run(args.length > 0 ? args[0] : "data/champions/v6/female-p50.json", args.length > 1 ? Long.parseLong(args[1]) : 10000,
                     args.length > 2 ? Long.parseLong(args[2]) : 1, last);
        StringBuilder b = new StringBuilder(Long.toUnsignedString(h));
        for (double v : last) b.append(String.format(" %.17g", v));
        System.out.println(b);
    }
}
