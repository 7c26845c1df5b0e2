package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import java.lang.management.ManagementFactory;
import org.junit.jupiter.api.Test;
import org.neatbiped.examples.ControllerLoop;

/** Handles, errors and arrays: close() idempotent, children keep parents, exceptions carry the status. */
class HandlesTest {
    static NeatConfig bipedConfig() {
        return new NeatConfig(NeatBiped.NB_CONTROLLER_NUM_INPUTS, NeatBiped.NB_CONTROLLER_NUM_OUTPUTS);
    }

    /** Java names (the overlay's %rename): no public method of the jar's classes has an underscore,
     *  and no class is named in C style (nb_status -> Status). */
    @Test
    void namesAreJavaStyle() throws Exception {
        java.util.List<String> bad = new java.util.ArrayList<>();
        int classes = 0;
        try (java.util.jar.JarFile jar = new java.util.jar.JarFile(
                 java.nio.file.Path.of(NeatBiped.class.getProtectionDomain().getCodeSource().getLocation().toURI()).toFile())) {
            for (java.util.jar.JarEntry e : java.util.Collections.list(jar.entries())) {
                String n = e.getName();
                if (!n.startsWith("org/neatbiped/") || !n.endsWith(".class") || n.contains("$") || n.indexOf('/', 14) >= 0) continue;
                String cn = n.substring(0, n.length() - 6).replace('/', '.');
                if (cn.endsWith(".NeatBipedJNI")) continue;                  // SWIG's native declarations
                Class<?> c = Class.forName(cn);
                classes++;
                if (!Character.isUpperCase(c.getSimpleName().charAt(0)) || c.getSimpleName().contains("_")) bad.add(cn);
                for (java.lang.reflect.Method m : c.getDeclaredMethods())
                    if (java.lang.reflect.Modifier.isPublic(m.getModifiers()) && m.getName().contains("_")) bad.add(cn + "." + m.getName());
            }
        }
        assertTrue(classes > 30, "only " + classes + " classes found");
        assertTrue(bad.isEmpty(), "not Java-style: " + bad);
    }

    @Test
    void loadedFromTheJar() {
        assertEquals("jar", NativeLoader.source(), "the suite runs without java.library.path");
        assertFalse(NeatBiped.version().isEmpty());
    }

    @Test
    void closeIsIdempotentAndAClosedHandleThrows() throws InterruptedException {
        int base = Env.quiesce();
        NeatConfig cfg = bipedConfig();
        Genome g = Genome.minimal(cfg, 1);
        assertEquals(base + 1, NeatBiped.liveObjects());
        g.close();
        g.close();
        assertTrue(g.isClosed());
        assertEquals(base, NeatBiped.liveObjects());
        IllegalStateException e = assertThrows(IllegalStateException.class, g::numNodes);
        assertTrue(e.getMessage().contains("closed"), e.getMessage());
        assertThrows(IllegalStateException.class, () -> new Controller(g));   // as an argument too
        cfg.close();
    }

    @Test
    void aChildKeepsItsParentAlive() throws InterruptedException {
        int base = Env.quiesce();
        NeatConfig cfg = bipedConfig();
        cfg.setPopSize(10);
        Population pop = new Population(cfg, 1);
        Genome view = pop.genome(3);
        int nodes = view.numNodes();
        pop.close();                                   // the C population stays for its view
        assertThrows(IllegalStateException.class, pop::size);
        assertEquals(nodes, view.numNodes());
        assertEquals(base + 2, NeatBiped.liveObjects());
        view.close();                                  // the last child: both go
        assertEquals(base, NeatBiped.liveObjects());

        Genome g = Genome.minimal(cfg, 2);
        Controller c = new Controller(g);
        g.close();                                     // the controller keeps what it needs
        Network net = c.net();
        ControllerState st;
        try (Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m)) {
            st = new ControllerState(c, sc);
        }
        c.close();
        assertEquals(NeatBiped.NB_CONTROLLER_NUM_INPUTS, net.numInputs());
        double[] out = new double[7];
        st.step(new double[16], out);
        st.close();
        net.close();
        assertEquals(base, NeatBiped.liveObjects());

        TrialConfig tc = new TrialConfig();
        BipedConfig bc = tc.getBiped();
        tc.close();
        bc.setPdGain(21);                             // still the trial config's memory, still alive
        assertEquals(21, bc.getPdGain());
        bc.close();
        cfg.close();
    }

    @Test
    void statusesBecomeExceptionsWithNameAndMessage() {
        for (int s = Status.NB_ERR_INVALID_ARG; s <= Status.NB_ERR_INTERNAL; s++) {
            final int st = s;
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> NeatBiped.raiseStatus(st, "boom " + st));
            assertEquals(st, e.status());
            assertTrue(e.statusName().startsWith("NB_ERR_"), e.statusName());
            assertEquals("boom " + st, e.detail());
        }
        NeatBipedException e = assertThrows(NeatBipedException.class, () -> Morphology.fromName("femail-p50"));
        assertEquals("NB_ERR_NOT_FOUND", e.statusName());
        assertTrue(e.getMessage().contains("femail-p50"), e.getMessage());
    }

    @Test
    void arraysAreCheckedAndTheStepAllocatesNothing() {
        try (NeatConfig cfg = bipedConfig(); Genome g = Genome.minimal(cfg, 1); Controller c = new Controller(g);
             Morphology m = Morphology.fromName("female-p50"); ControllerScales sc = ControllerScales.forMorph(m);
             ControllerState st = new ControllerState(c, sc)) {
            double[] s = new double[16], out = new double[7];
            NeatBipedException e = assertThrows(NeatBipedException.class, () -> st.step(new double[15], out));
            assertTrue(e.getMessage().contains("15 values given, 19 needed (or 16 without"), e.getMessage());
            assertThrows(IllegalArgumentException.class, () -> st.step(s, new double[6]));
            s[3] = Double.NaN;
            java.util.Arrays.fill(out, 42);
            assertThrows(NeatBipedException.class, () -> st.step(s, out));
            for (double v : out) assertEquals(42, v);  // no output written on error
            s[3] = 0;
            long[] x = {1};
            com.sun.management.ThreadMXBean tb = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
            for (int i = 0; i < 20000; i++) { ControllerLoop.sensors(x, s); st.step(s, out); }   // warm-up
            long id = Thread.currentThread().getId();
            long before = tb.getThreadAllocatedBytes(id);
            for (int i = 0; i < 100000; i++) { ControllerLoop.sensors(x, s); st.step(s, out); }
            long bytes = tb.getThreadAllocatedBytes(id) - before;
            assertTrue(bytes < 4096, bytes + " bytes allocated by 100,000 steps");
        }
    }

    @Test
    void arraysOfHandlesAndCounts() {
        try (NeatConfig cfg = bipedConfig(); Genome g = Genome.minimal(cfg, 1); Digraph d = Digraph.fromGenome(g);
             MotifConfig mc = new MotifConfig()) {
            mc.setSize(3);
            mc.setNumRandom(4);
            try (MotifResult a = NeatBiped.motifAnalyze(d, mc); MotifResult pool = NeatBiped.motifPool(new MotifResult[] {a, a})) {
                assertEquals(4, pool.numRandom());     // random network r of the pool: the sum of each one's r
                long[] real = new long[a.numMotifs()];
                pool.realCountsInto(real);
                long[] one = new long[a.numMotifs()];
                a.realCountsInto(one);
                for (int i = 0; i < real.length; i++) assertEquals(2 * one[i], real[i]);
                assertThrows(NeatBipedException.class, () -> NeatBiped.motifPool(new MotifResult[] {a, null}));
                MotifResult closed = NeatBiped.motifAnalyze(d, mc);
                closed.close();
                assertThrows(IllegalStateException.class, () -> NeatBiped.motifPool(new MotifResult[] {a, closed}));
            }
            int[] edges = new int[2 * d.numEdges()];
            d.edgesInto(edges);
            try (Digraph e = new Digraph(d.numNodes(), edges)) { assertEquals(d.numEdges(), e.numEdges()); }
        }
        try (NeatConfig cfg = bipedConfig(); Genome g = Genome.minimal(cfg, 2); Morphology m = Morphology.fromName("female-p50");
             TrialConfig tc = new TrialConfig()) {
            tc.setDurationS(0.5);
            try (Replay r = Replay.run(g, m, tc, 0.0, "minimal")) {
                assertTrue(r.numFrames() > 2);
                assertTrue(NeatBiped.replaysToHtml(new Replay[] {r, r}).contains("minimal"));
            }
        }
    }
}
