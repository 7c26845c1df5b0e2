package org.neatbiped.examples;

import org.neatbiped.*;

/** A bad or truncated file: the NeatBipedException names the status, the file and the field.
 *  java -cp neatbiped.jar:. org.neatbiped.examples.BadFile broken.json */
public final class BadFile {
    private BadFile() {}

    /** The exception loading path gives (null if it loads). */
    public static NeatBipedException loadError(String path) {
        try (ChampionDocument doc = ChampionDocument.load(path)) {
            return null;
        } catch (NeatBipedException e) {
            return e;
        }
    }

    public static void main(String[] args) {
        NeatBipedException e = loadError(args[0]);
        if (e == null) { System.out.println(args[0] + ": loads"); return; }
        System.out.println(e.statusName() + " (" + e.status() + "): " + e.detail());
        System.exit(1);
    }
}
