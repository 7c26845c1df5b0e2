package org.neatbiped;

/** java-test's second run: prints how the JNI library was found and fails unless it is args[0]. */
public final class LoaderCheck {
    private LoaderCheck() {}

    public static void main(String[] args) {
        String v = NeatBiped.version();
        System.out.println("neatbiped " + v + " loaded from " + NativeLoader.source());
        if (!NativeLoader.source().equals(args[0])) System.exit(1);
    }
}
