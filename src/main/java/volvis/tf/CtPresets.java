package volvis.tf;

import java.util.ArrayList;
import java.util.List;
import volvis.volume.DataType;
import volvis.volume.Histogram;
import volvis.volume.Volume;

/**
 * Transfer functions for CT, placed from the data rather than from Hounsfield units, since CT files
 * come in HU, HU + 1024 and rescaled ranges alike. A volume looks like CT when its samples are
 * integers (of an integer type, or whole numbers in floats: {@link #wholeNumbers}) spanning at least 1000 units with a spike of air or of outside-the-scanner at the bottom
 * (more than a tenth of the voxels in the lowest hundredth of the range). Two levels are read from
 * the histogram: {@code soft}, the most populous value above that spike (soft tissue, or the
 * scanner's background inside the body's outline), and {@code dense}, the 99.5th percentile of the
 * voxels above the spike (bone, contrast, metal); a scanner's padding far below air is left out first
 * ({@link #paddingTop}). The presets lie between them; each is transparent
 * black at the volume's minimum, has its knots at the fractions below of the way from {@code soft}
 * to {@code dense} (opacity as a share of the top opacity), reaches the top opacity at {@code dense}
 * and keeps it to the maximum:
 * <ul>
 *   <li>ct-soft-tissue: skin and soft tissue faint and warm just above {@code soft}, bone opaque and
 *       ivory from half way up (the default for CT): 0.02 (0), 0.08 (0.08), 0.2 (0.02), 0.4 (0),
 *       0.55 (0.7);
 *   <li>ct-bone: transparent up to 45 % of the way, ivory bone above: 0.45 (0), 0.6 (0.6);
 *   <li>ct-vessels: contrast-filled vessels red from 25 % to 45 %, bone light above: 0.22 (0),
 *       0.3 (0.5), 0.45 (0.6), 0.6 (0.9).
 * </ul>
 */
public final class CtPresets {
    public static final List<String> NAMES = List.of("ct-soft-tissue", "ct-bone", "ct-vessels");
    /** Bone's opacity per unit distance: a surface, so that four units of it let a tenth of the light through. */
    public static final double TOP_OPACITY = DefaultTransferFunctions.topOpacity(4);
    private static final int BINS = 512;
    /** A minimum below this is a scanner's padding when a gap follows it ({@link #paddingTop}). */
    private static final double PADDING_BELOW = -1500;

    private CtPresets() {
    }

    public static boolean looksLikeCt(Volume v) {
        if (!(v.max() - v.min() >= 1000) || !wholeNumbers(v)) {
            return false;
        }
        Histogram h = Histogram.of(v, 100);
        return h.count(0) > 0.1 * h.total();
    }

    /** Voxels tested by {@link #wholeNumbers} in a float volume: evenly spread, at most this many. */
    static final int WHOLE_NUMBER_PROBES = 1 << 20;
    /** The largest magnitude a CT's voxels take: 16 bits, as the scanners' integers hold (HU, HU + 1024 and padding). */
    private static final float FLOAT_CT_LIMIT = 65536;

    /**
     * Whether {@code v} holds integers within 16 bits' range: a 16- or 32-bit integer type, or floats whose finite
     * values are whole numbers (a CT that a NIfTI's {@code scl_slope} 1 and an integer {@code scl_inter} made float, or one
     * converted to float), judged on at most {@link #WHOLE_NUMBER_PROBES} voxels spread evenly over the volume.
     */
    static boolean wholeNumbers(Volume v) {
        DataType t = v.type();
        if (t == DataType.SHORT || t == DataType.USHORT || t == DataType.INT || t == DataType.UINT) {
            // 32-bit integers past 16 bits are counts or labels, not a scanner's units: as for floats below
            return v.min() >= -FLOAT_CT_LIMIT && v.max() <= FLOAT_CT_LIMIT;
        }
        if (t != DataType.FLOAT && t != DataType.DOUBLE) {
            return false;
        }
        // every value is finite: a volume holds its NaN and infinities as its minimum
        float[] values = v.values();
        int stride = Math.max(1, values.length / WHOLE_NUMBER_PROBES);
        for (int i = 0; i < values.length; i += stride) {
            float x = values[i];
            // beyond 16 bits a float is whole whatever it measures (every float from 2^24 up is): a simulation's
            // pressures, not a CT's units
            if (x != (float) Math.rint(x) || Math.abs(x) > FLOAT_CT_LIMIT) {
                return false;
            }
        }
        return true;
    }

    /** {soft, dense}: the soft-tissue level and the dense level (see the class comment). */
    public static double[] levels(Volume v) {
        Histogram h = Histogram.of(v, BINS);
        double lo = v.min();
        double above = paddingTop(v, h);
        if (!Double.isNaN(above)) {
            // the levels are read above the padding, which falls into the bottom bin with the air
            lo = above;
            h = Histogram.of(v.values(), lo, v.max(), BINS);
        }
        double width = (v.max() - lo) / BINS;
        // the air spike: the bottom bins while they hold more than their share
        int first = 0;
        while (first < BINS / 10 && h.count(first) > 2.0 * h.total() / BINS) {
            first++;
        }
        first = Math.max(first, 1);
        int mode = first;
        long rest = 0;
        for (int b = first; b < BINS; b++) {
            rest += h.count(b);
            if (h.count(b) > h.count(mode)) {
                mode = b;
            }
        }
        long seen = 0;
        int dense = BINS - 1;
        for (int b = first; b < BINS; b++) {
            seen += h.count(b);
            if (seen >= 0.995 * rest) {
                dense = b;
                break;
            }
        }
        double soft = lo + (mode + 0.5) * width;
        double d = lo + (dense + 0.5) * width;
        if (!(d > soft)) {
            d = v.max();
        }
        return new double[] {soft, d};
    }

    /**
     * Where the data above a scanner's padding begins, or NaN without padding. Scanners mark the voxels outside their
     * field of view with one value far below air (-2000, -2048, -3024 or -32768 in Hounsfield units), which would
     * otherwise be taken for the air spike and put air in soft tissue's place. Padding is a minimum below -1500
     * followed by an empty twentieth of the 512 bins; the data begins at the next bin that holds voxels (its lower edge).
     */
    static double paddingTop(Volume v, Histogram h) {
        if (!(v.min() < PADDING_BELOW)) {
            return Double.NaN;
        }
        int k = 1;
        while (k < BINS && h.count(k) == 0) {
            k++;
        }
        if (k <= BINS / 20 || k >= BINS) {
            return Double.NaN;
        }
        return v.min() + k * (v.max() - v.min()) / BINS;
    }

    /** The preset {@code name} (one of {@link #NAMES}) for {@code v}, top opacity {@code top} per unit distance. */
    public static TransferFunction create(String name, Volume v, double top) {
        double[] l = levels(v);
        double s = l[0];
        double span = l[1] - l[0];
        List<ControlPoint> p = new ArrayList<>();
        p.add(new ControlPoint(v.min(), new TFColor(0, 0, 0, 0)));
        switch (name) {
            case "ct-soft-tissue" -> {
                p.add(new ControlPoint(s + 0.02 * span, new TFColor(0.55, 0.25, 0.15, 0)));
                p.add(new ControlPoint(s + 0.08 * span, new TFColor(0.85, 0.5, 0.35, 0.08 * top)));
                p.add(new ControlPoint(s + 0.2 * span, new TFColor(0.9, 0.6, 0.45, 0.02 * top)));
                p.add(new ControlPoint(s + 0.4 * span, new TFColor(0.95, 0.85, 0.7, 0)));
                p.add(new ControlPoint(s + 0.55 * span, new TFColor(1, 0.95, 0.85, 0.7 * top)));
                p.add(new ControlPoint(l[1], new TFColor(1, 1, 0.95, top)));
            }
            case "ct-bone" -> {
                p.add(new ControlPoint(s + 0.45 * span, new TFColor(0.8, 0.7, 0.55, 0)));
                p.add(new ControlPoint(s + 0.6 * span, new TFColor(0.95, 0.88, 0.75, 0.6 * top)));
                p.add(new ControlPoint(l[1], new TFColor(1, 1, 0.95, top)));
            }
            case "ct-vessels" -> {
                p.add(new ControlPoint(s + 0.22 * span, new TFColor(0.6, 0.05, 0.05, 0)));
                p.add(new ControlPoint(s + 0.3 * span, new TFColor(0.85, 0.15, 0.1, 0.5 * top)));
                p.add(new ControlPoint(s + 0.45 * span, new TFColor(0.95, 0.4, 0.3, 0.6 * top)));
                p.add(new ControlPoint(s + 0.6 * span, new TFColor(1, 0.95, 0.9, 0.9 * top)));
                p.add(new ControlPoint(l[1], new TFColor(1, 1, 1, top)));
            }
            default -> throw new IllegalArgumentException("no CT preset '" + name + "' (" + String.join(", ", NAMES) + ")");
        }
        if (v.max() > l[1]) {
            p.add(new ControlPoint(v.max(), new TFColor(1, 1, 1, top)));
        }
        return new TransferFunction(p, name);
    }
}
