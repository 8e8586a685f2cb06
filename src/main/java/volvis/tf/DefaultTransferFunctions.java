package volvis.tf;

import java.util.ArrayList;
import java.util.List;
import volvis.volume.GradientVolume;
import volvis.volume.Histogram;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * First transfer functions chosen from the data, so that a field shows its structure without hand
 * tuning whatever its units (pressures of 10^8 beside volume fractions in [0, 1]).
 *
 * <p>1D: the histogram's spikes, bins holding more than {@link #SPIKE_SHARE} of the voxels
 * (background, a constant medium, the 0 and 1 of a volume fraction), are set aside; the ramp runs
 * between the 2nd and the 99.5th percentile of the other values, transparent below, through warm
 * colours to a light, half-opaque top (per unit distance: {@code Scene.opacityUnit}). A field without
 * such values (a constant, or two spikes only) ramps over its whole range.
 *
 * <p>2D (Levoy's isovalue contours): one widget at the value, inside that ramp, whose voxels have the
 * largest mean gradient magnitude in the joint histogram (the sharpest boundary), with a radius of two
 * voxels (so that the band is at least two sample steps thick and does not ring).
 */
public final class DefaultTransferFunctions {
    /** A bin holding more than this share of the voxels is background, not structure. */
    public static final double SPIKE_SHARE = 0.1;
    /** The name of the 1D default, as the editor's preset list shows it. */
    public static final String NAME = "Default (from the data)";
    static final double LOW_PERCENTILE = 0.02;
    static final double HIGH_PERCENTILE = 0.995;
    /** The ramp below a constant volume's one value, as a share of its magnitude when that is more than a unit: 128 float ulps. */
    static final double CONSTANT_RAMP = 0x1p-16;

    private DefaultTransferFunctions() {
    }

    /** The value range worth seeing: {lo, hi} between the percentiles of the values outside the spikes. */
    public static double[] interestingRange(Histogram h) {
        long total = h.total();
        long rest = 0;
        boolean[] spike = new boolean[h.bins()];
        for (int b = 0; b < h.bins(); b++) {
            spike[b] = h.count(b) > SPIKE_SHARE * total;
            rest += spike[b] ? 0 : h.count(b);
        }
        double lo = h.min();
        double hi = h.max();
        if (!(hi > lo)) {
            // one value: a ramp a unit wide below it, wider where a float cannot tell a unit apart (from 2^24 up)
            return new double[] {lo - Math.max(1, Math.abs(lo) * CONSTANT_RAMP), hi};
        }
        if (rest < 0.001 * total || rest == 0) {
            return new double[] {lo, hi};
        }
        double width = (hi - lo) / h.bins();
        long seen = 0;
        double a = Double.NaN;
        double z = Double.NaN;
        for (int b = 0; b < h.bins(); b++) {
            if (spike[b]) {
                continue;
            }
            long before = seen;
            seen += h.count(b);
            if (Double.isNaN(a) && seen >= LOW_PERCENTILE * rest) {
                a = lo + (b + fraction(before, h.count(b), LOW_PERCENTILE * rest)) * width;
            }
            if (Double.isNaN(z) && seen >= HIGH_PERCENTILE * rest) {
                z = lo + (b + fraction(before, h.count(b), HIGH_PERCENTILE * rest)) * width;
            }
        }
        if (Double.isNaN(z)) {
            z = hi;
        }
        if (!(z > a)) {
            z = Math.min(hi, a + width);
            a = Math.max(lo, z - 2 * width);
        }
        return new double[] {a, z};
    }

    private static double fraction(long before, long count, double target) {
        return count == 0 ? 0 : Math.max(0, Math.min(1, (target - before) / count));
    }

    /** The 1D default over {@code h} with the top opacity of {@link #oneD(Histogram, double)} for a path of 16 units. */
    public static TransferFunction oneD(Histogram h) {
        return oneD(h, 16);
    }

    /**
     * The top opacity (per unit distance) at which {@code path} units of the brightest values let 10 %
     * of the light through: 1 − 0.1^(1/path), at most 0.5.
     */
    public static double topOpacity(double path) {
        return Math.min(0.5, 1 - Math.pow(0.1, 1 / Math.max(1, path)));
    }

    /**
     * The 1D default over {@code h} (a histogram of one step or of all steps of a field) for a volume
     * across which a ray runs about {@code 4 * path} opacity units: the brightest values reach
     * {@link #topOpacity}, so that a quarter of the volume filled with them is nearly opaque and a
     * field whose bulk lies in the ramp stays see-through.
     */
    public static TransferFunction oneD(Histogram h, double path) {
        double top = topOpacity(path);
        double[] r = interestingRange(h);
        double lo = r[0];
        double hi = r[1];
        double span = hi - lo;
        List<ControlPoint> pts = new ArrayList<>();
        if (h.min() < lo) {
            pts.add(new ControlPoint(h.min(), new TFColor(0, 0, 0, 0)));
        }
        pts.add(new ControlPoint(lo, new TFColor(0.75, 0.35, 0.2, 0)));
        pts.add(new ControlPoint(lo + 0.25 * span, new TFColor(0.95, 0.55, 0.3, 0.3 * top)));
        pts.add(new ControlPoint(lo + 0.6 * span, new TFColor(1.0, 0.8, 0.5, 0.65 * top)));
        pts.add(new ControlPoint(hi, new TFColor(1, 1, 0.9, top)));
        if (h.max() > hi) {
            pts.add(new ControlPoint(h.max(), new TFColor(1, 1, 0.9, top)));
        }
        return new TransferFunction(pts, NAME);
    }

    /**
     * The first 1D transfer function of {@code v}: a CT preset ({@link CtPresets}, soft tissue and
     * bone) when the volume looks like CT, else {@link #oneD(Histogram, double)} over {@code h} (the
     * step's histogram, or the field's over all steps), scaled for the volume's size in units of
     * {@code unit} (the opacity unit distance).
     */
    public static TransferFunction forVolume(Volume v, Histogram h, double unit) {
        double path = path(v.grid(), unit);
        if (CtPresets.looksLikeCt(v)) {
            // the data's default, though made by the CT preset: the editor names it so
            return new TransferFunction(CtPresets.create("ct-soft-tissue", v, CtPresets.TOP_OPACITY).points(), NAME);
        }
        return oneD(h, path);
    }

    /** The path of {@link #oneD(Histogram, double)} for a grid: a quarter of its diagonal, in opacity units. */
    public static double path(volvis.volume.Grid g, double opacityUnit) {
        return 0.25 * g.worldDiagonal() / opacityUnit;
    }

    /**
     * The 2D default: a widget on the sharpest boundary within the 1D default's range, from the joint
     * histogram of {@code g}; {@code voxel} is the grid's smallest spacing.
     */
    public static TransferFunction2D twoD(GradientVolume g, JointHistogram jh, Histogram h, double voxel) {
        double[] r = interestingRange(h);
        int best = -1;
        double bestMean = -1;
        double width = (jh.maxValue() - jh.minValue()) / jh.valueBins();
        double gWidth = jh.maxGradient() / jh.gradientBins();
        for (int a = 0; a < jh.valueBins(); a++) {
            double value = jh.minValue() + (a + 0.5) * width;
            if (value < r[0] || value > r[1]) {
                continue;
            }
            long n = 0;
            double sum = 0;
            for (int b = 0; b < jh.gradientBins(); b++) {
                long c = jh.count(a, b);
                n += c;
                sum += c * (b + 0.5) * gWidth;
            }
            // a few voxels with a large gradient are noise, not a boundary
            if (n > 0 && n >= 1e-4 * h.total() && sum / n > bestMean) {
                bestMean = sum / n;
                best = a;
            }
        }
        double fv = best >= 0 ? jh.minValue() + (best + 0.5) * width : 0.5 * (r[0] + r[1]);
        return new TransferFunction2D(List.of(new TriangleWidget(fv, 2 * voxel, 0.7, 0.95, 0.8, 0.55)));
    }
}
