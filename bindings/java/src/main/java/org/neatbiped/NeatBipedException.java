package org.neatbiped;

/**
 * A C status other than NB_OK: {@link #status()} is the status code (a Status constant), {@link #statusName()}
 * its name ("NB_ERR_PARSE") and the message the C library's (it names the file, field and value).
 */
public class NeatBipedException extends RuntimeException {
    private static final long serialVersionUID = 1L;
    private final int status;
    private final String statusName;

    public NeatBipedException(int status, String statusName, String message) {
        super(statusName + ": " + message);
        this.status = status;
        this.statusName = statusName;
    }

    /** The status code (Status.NB_ERR_PARSE, ...). */
    public int status() { return status; }

    /** The status name, e.g. "NB_ERR_SCHEMA". */
    public String statusName() { return statusName; }

    /** The C library's message alone. */
    public String detail() {
        String m = getMessage();
        return m.substring(Math.min(m.length(), statusName.length() + 2));
    }
}
