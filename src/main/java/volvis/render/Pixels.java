package volvis.render;

/** Packing of colours into opaque ARGB ints. */
public final class Pixels {
    private Pixels() {
    }

    /** Opaque ARGB from channels in [0, 1], clamped, rounded to the nearest level. */
    public static int argb(float r, float g, float b) {
        return 0xFF000000 | (channel(r) << 16) | (channel(g) << 8) | channel(b);
    }

    static int channel(float c) {
        int v = (int) (c * 255f + 0.5f);
        return v < 0 ? 0 : (v > 255 ? 255 : v);
    }

    public static int red(int argb) {
        return (argb >> 16) & 0xFF;
    }

    public static int green(int argb) {
        return (argb >> 8) & 0xFF;
    }

    public static int blue(int argb) {
        return argb & 0xFF;
    }
}
