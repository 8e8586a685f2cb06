package volvis.render;

/**
 * The values a colour-mapped mode ({@link RenderMode#usesColourMap}) puts at the two ends of its colour map (a
 * radiologist's window: level ± width / 2), or {@link #AUTO}: the slicer then windows the volume's values of
 * interest ({@link ColourMap#window(volvis.volume.Volume, RenderSettings)}), the other modes its whole range.
 *
 * @param lo the value shown as the map's bottom (black in grey), and every value below it
 * @param hi the value shown as the map's top, and every value above it
 */
public record ColourWindow(double lo, double hi) {
    /** No window given: chosen from the data. */
    public static final ColourWindow AUTO = new ColourWindow(Double.NaN, Double.NaN);

    public ColourWindow {
        boolean auto = Double.isNaN(lo) && Double.isNaN(hi);
        // the frames map values as floats: ends past a float's range, or a width past it, would map every value to 0 or NaN
        if (!auto && !(Math.abs(lo) <= Float.MAX_VALUE && Math.abs(hi) <= Float.MAX_VALUE && hi > lo
                && Float.isFinite((float) hi - (float) lo))) {
            throw new IllegalArgumentException("a colour window needs two values within a float's range, the first below the second: "
                    + lo + ", " + hi);
        }
    }

    /** True for {@link #AUTO}. */
    public boolean automatic() {
        return Double.isNaN(lo);
    }
}
