package org.neatbiped;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/**
 * Loads the JNI library libneatbiped_jni: System.loadLibrary (java.library.path) first, else the
 * copy packed in the jar (/org/neatbiped/native/&lt;os&gt;-&lt;arch&gt;/), extracted to a temporary
 * folder and System.load-ed. -Dneatbiped.jni=/path/libneatbiped_jni.so forces a file.
 */
public final class NativeLoader {
    private static boolean loaded;

    private NativeLoader() {}

    /** The folder name of this platform inside the jar, e.g. "linux-x86_64". */
    public static String platform() {
        String os = System.getProperty("os.name").toLowerCase().replaceAll("[^a-z]", "");
        if (os.startsWith("linux")) os = "linux";
        else if (os.startsWith("mac")) os = "macos";
        else if (os.startsWith("windows")) os = "windows";
        String arch = System.getProperty("os.arch").toLowerCase();
        if (arch.equals("amd64")) arch = "x86_64";
        if (arch.equals("arm64")) arch = "aarch64";
        return os + "-" + arch;
    }

    private static String source;

    /** How the library was found: "file" (-Dneatbiped.jni), "java.library.path" or "jar"; null before load(). */
    public static synchronized String source() { return source; }

    public static synchronized void load() {
        if (loaded) return;
        String forced = System.getProperty("neatbiped.jni");
        if (forced != null) {
            System.load(forced);
            source = "file";
            loaded = true;
            return;
        }
        UnsatisfiedLinkError first;
        try {
            System.loadLibrary("neatbiped_jni");
            source = "java.library.path";
            loaded = true;
            return;
        } catch (UnsatisfiedLinkError e) {
            first = e;
        }
        String name = System.mapLibraryName("neatbiped_jni");
        String res = "/org/neatbiped/native/" + platform() + "/" + name;
        try (InputStream in = NativeLoader.class.getResourceAsStream(res)) {
            if (in == null) {
                UnsatisfiedLinkError e = new UnsatisfiedLinkError("neatbiped: " + name + " is neither in java.library.path ("
                        + first.getMessage() + ") nor in the jar at " + res);
                throw e;
            }
            Path dir = Files.createTempDirectory("neatbiped-jni");
            Path lib = dir.resolve(name);
            Files.copy(in, lib, StandardCopyOption.REPLACE_EXISTING);
            System.load(lib.toAbsolutePath().toString());
            source = "jar";
            lib.toFile().deleteOnExit();
            dir.toFile().deleteOnExit();
            loaded = true;
        } catch (IOException e) {
            throw new UnsatisfiedLinkError("neatbiped: extracting " + res + ": " + e);
        }
    }
}
