package org.neatbiped;

import static org.junit.jupiter.api.Assertions.*;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** The Java code blocks of README.md and bindings/java/README.md compile and run as written. */
class ReadmeTest {
    @ParameterizedTest
    @ValueSource(strings = {"README.md", "bindings/java/README.md"})
    void readmeJavaRuns(String readme, @TempDir Path dir) throws Exception {
        Matcher m = Pattern.compile("```java\n(.*?)```", Pattern.DOTALL).matcher(Files.readString(Env.ROOT.resolve(readme)));
        assertTrue(m.find(), "no java block in " + readme);
        String code = m.group(1).replaceAll("(?m)^import .*$", "");
        Path src = dir.resolve("ReadmeMain.java");
        Files.writeString(src, "import org.neatbiped.*;\npublic class ReadmeMain { public static void main(String[] a) throws Exception {\n"
                               + code + "\n} }\n");
        int rc = ToolProvider.getSystemJavaCompiler().run(null, null, null, "-d", dir.toString(), "-cp",
                                                            Path.of(NeatBiped.class.getProtectionDomain().getCodeSource().getLocation().toURI()).toString(), src.toString());
        assertEquals(0, rc, "javac of " + readme + "'s block");
        PrintStream old = System.out;
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        String cwd = System.getProperty("user.dir");
        try (URLClassLoader cl = new URLClassLoader(new URL[] {dir.toUri().toURL()}, getClass().getClassLoader())) {
            System.setOut(new PrintStream(buf, true));
            cl.loadClass("ReadmeMain").getMethod("main", String[].class).invoke(null, (Object) new String[0]);
        } finally {
            System.setOut(old);
        }
        assertEquals(Env.ROOT.toString(), Path.of(cwd).toAbsolutePath().toString(), "the blocks use paths from the repository root");
        assertTrue(buf.toString().startsWith("3.82196613080921"), buf.toString());
    }
}
