package volvis.render;

/** A finished frame: opaque ARGB pixels, row by row from the top, and how it was made. */
public record RenderResult(int[] argb, int width, int height, boolean interactive, long nanos, int threads) {
    public int pixel(int x, int y) {
        return argb[y * width + x];
    }

    public double millis() {
        return nanos / 1e6;
    }
}
