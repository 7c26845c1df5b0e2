package org.neatbiped;

import java.lang.ref.Cleaner;
import java.util.function.LongConsumer;

/**
 * Base of every class of the bindings: one C object.
 *
 * <p>{@link #close()} is idempotent; objects not closed are freed by a {@link Cleaner} once
 * unreachable (no finalizer). The C object is freed exactly once: the handle's own reference and
 * one reference per live child (a Population's genome views, a Trial's biped, a Network's states,
 * ...) are counted, and the C memory goes when the count reaches zero, children first. A handle
 * used after close() throws {@link IllegalStateException}. Closing must not race with calls on
 * the same object from another thread.
 */
public abstract class NativeHandle implements AutoCloseable {
    private static final Cleaner CLEANER = Cleaner.create();

    /** The C side of a handle; reachable from its Cleaner and from its children, never from the proxy's users. */
    static final class Ref implements Runnable {
        private long ptr;
        private final LongConsumer deleter;
        private int refs = 1;
        private Ref parent;

        Ref(long ptr, LongConsumer deleter) { this.ptr = ptr; this.deleter = deleter; }

        synchronized void retain() {
            if (refs <= 0) throw new IllegalStateException("the parent object is already freed");
            refs++;
        }

        /** Drops one reference; the last one frees the C object, then releases the parent. */
        void release() {
            long p = 0;
            Ref up = null;
            synchronized (this) {
                if (refs <= 0) return;
                if (--refs > 0) return;
                p = ptr;
                ptr = 0;
                up = parent;
                parent = null;
            }
            if (p != 0 && deleter != null) deleter.accept(p);
            if (up != null) up.release();
        }

        /** Run once by the Cleaner (explicit close() or unreachability): the proxy's reference. */
        @Override public void run() { release(); }
    }

    protected transient long swigCPtr;
    private final Ref ref;
    private final Cleaner.Cleanable cleanable;
    private final String className;

    protected NativeHandle(long cPtr, LongConsumer deleter, String className) {
        this.swigCPtr = cPtr;
        this.className = className;
        this.ref = new Ref(cPtr, deleter);
        this.cleanable = cPtr != 0 ? CLEANER.register(this, ref) : null;
    }

    /** The pointer, or IllegalStateException once closed. */
    protected final long livePtr() {
        long p = swigCPtr;
        if (p == 0) throw new IllegalStateException(className + " is closed");
        return p;
    }

    /** True once close() was called (or the object never had a C side). */
    public final boolean isClosed() { return swigCPtr == 0; }

    /** Frees the C object now (or, with children alive, when the last one goes); idempotent. */
    @Override public void close() {
        synchronized (this) {
            if (swigCPtr == 0) return;
            swigCPtr = 0;
        }
        if (cleanable != null) cleanable.clean();   // at most once, whoever calls it
    }

    /** This handle keeps p's C object alive until it is freed itself. */
    protected final void parent(NativeHandle p) {
        if (p == null || p.cleanable == null) return;
        p.ref.retain();
        synchronized (ref) {
            if (ref.parent != null) ref.parent.release();
            ref.parent = p.ref;
        }
    }

    /** Makes this handle the parent of child (returned). */
    protected final <T extends NativeHandle> T adopt(T child) {
        if (child != null) child.parent(this);
        return child;
    }

    /** Pointers of handles for a C call taking an array of objects (null elements pass NULL, which
     *  the C call refuses with its message); a closed one throws. */
    static long[] ptrs(NativeHandle[] hs) {
        if (hs == null) throw new NullPointerException("array is null");
        long[] p = new long[hs.length];
        for (int i = 0; i < hs.length; i++) p[i] = hs[i] == null ? 0 : hs[i].livePtr();
        return p;
    }

    @Override public String toString() {
        return swigCPtr == 0 ? className + "[closed]" : className + "@" + Long.toHexString(swigCPtr);
    }
}
