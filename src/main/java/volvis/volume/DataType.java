package volvis.volume;

/**
 * The sample types a volume file may hold. Values are converted to {@code float} on load (exact for
 * every type up to 16 bits and for float; 32- and 64-bit integers beyond 2^24 lose their lowest bits,
 * doubles their precision beyond float's).
 */
public enum DataType {
    BYTE("byte", "unsigned char", 1, true, true),
    CHAR("char", "signed char", 1, true, false),
    SHORT("short", "short", 2, true, true),
    USHORT("ushort", "unsigned short", 2, true, true),
    INT("int", "int", 4, true, true),
    UINT("uint", "unsigned int", 4, true, false),
    LONG("long", "long long", 8, true, false),
    ULONG("ulong", "unsigned long long", 8, true, false),
    FLOAT("float", "float", 4, false, true),
    DOUBLE("double", "double", 8, false, false);

    private final String label;
    private final String cName;
    private final int bytes;
    private final boolean integral;
    private final boolean avs;

    DataType(String label, String cName, int bytes, boolean integral, boolean avs) {
        this.label = label;
        this.cName = cName;
        this.bytes = bytes;
        this.integral = integral;
        this.avs = avs;
    }

    /** The short name used in AVS headers and in {@code info}. */
    public String label() {
        return label;
    }

    /** The C type name, as VTK's readers report it ("unsigned char", "short", ...). */
    public String cName() {
        return cName;
    }

    public int bytesPerSample() {
        return bytes;
    }

    public boolean isIntegral() {
        return integral;
    }

    /** True for the types an AVS field file can hold (byte, short, ushort, int, float). */
    public boolean isAvs() {
        return avs;
    }

    /** The type named {@code label} in an AVS header, or {@code null} if there is none. */
    public static DataType fromLabel(String label) {
        for (DataType t : values()) {
            if (t.avs && t.label.equals(label)) {
                return t;
            }
        }
        return null;
    }

    /** The type of {@code bytes} bytes, integral or not and signed or not; null if there is none. */
    public static DataType of(int bytes, boolean integral, boolean signed) {
        if (!integral) {
            return bytes == 4 ? FLOAT : bytes == 8 ? DOUBLE : null;
        }
        return switch (bytes) {
            case 1 -> signed ? CHAR : BYTE;
            case 2 -> signed ? SHORT : USHORT;
            case 4 -> signed ? INT : UINT;
            case 8 -> signed ? LONG : ULONG;
            default -> null;
        };
    }
}
