package volvis.volume;

/** The sample types a volume file may hold. Values are converted to {@code float} on load. */
public enum DataType {
    BYTE("byte", 1, true),
    SHORT("short", 2, true),
    USHORT("ushort", 2, true),
    INT("int", 4, true),
    FLOAT("float", 4, false);

    private final String label;
    private final int bytes;
    private final boolean integral;

    DataType(String label, int bytes, boolean integral) {
        this.label = label;
        this.bytes = bytes;
        this.integral = integral;
    }

    /** The name used in AVS headers and in {@code info}. */
    public String label() {
        return label;
    }

    public int bytesPerSample() {
        return bytes;
    }

    public boolean isIntegral() {
        return integral;
    }

    /** The type named {@code label} in an AVS header, or {@code null} if there is none. */
    public static DataType fromLabel(String label) {
        for (DataType t : values()) {
            if (t.label.equals(label)) {
                return t;
            }
        }
        return null;
    }
}
