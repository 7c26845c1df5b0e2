package org.neatbiped;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/** The repository (NB_ROOT), its build folder (NB_BUILD) and the C programs the suite compares with. */
final class Env {
    private Env() {}

    static final Path ROOT = Path.of(System.getenv().getOrDefault("NB_ROOT", ".")).toAbsolutePath();
    static final Path BUILD = Path.of(System.getenv().getOrDefault("NB_BUILD", ROOT.resolve("build").toString()));

    /** The live handle count once earlier tests' garbage is gone (the Cleaner frees it in its own
     *  thread): collects until two readings agree, so a test can count from there. */
    static int quiesce() throws InterruptedException {
        int prev = -1;
        for (int k = 0; k < 100; k++) {
            System.gc();
            Thread.sleep(30);
            int n = NeatBiped.liveObjects();
            if (n == prev) return n;
            prev = n;
        }
        return prev;
    }

    static String data(String rel) { return ROOT.resolve("data").resolve(rel).toString(); }

    /** stdout of a C program (NB_REF: tests/bindings/nbref; or build/bin/NAME), failing on a non-zero exit. */
    static String run(String... cmd) throws IOException, InterruptedException {
        String[] c = cmd.clone();
        if (c[0].equals("nbref")) c[0] = System.getenv().getOrDefault("NB_REF", BUILD.resolve("tests/bindings/nbref").toString());
        else if (!c[0].contains("/")) c[0] = BUILD.resolve("bin").resolve(c[0]).toString();
        Process p = new ProcessBuilder(c).redirectError(ProcessBuilder.Redirect.INHERIT).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
        int rc = p.waitFor();
        if (rc != 0) throw new IOException(String.join(" ", c) + ": exit status " + rc);
        return out;
    }
}
