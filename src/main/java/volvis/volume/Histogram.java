package volvis.volume;

/**
 * Counts of values in equal-width bins over [min, max]. Works for negative and fractional values:
 * bin b covers [min + b w, min + (b + 1) w) with w = (max - min) / bins, and max falls in the last bin.
 */
public final class Histogram {
    private final double min;
    private final double max;
    private final long[] counts;
    private final long maxCount;

    private Histogram(double min, double max, long[] counts) {
        this.min = min;
        this.max = max;
        this.counts = counts;
        long m = 0;
        for (long c : counts) {
            m = Math.max(m, c);
        }
        this.maxCount = m;
    }

    /** A histogram of {@code values} over [min, max] with {@code bins} bins, counted on all cores. */
    public static Histogram of(float[] values, double min, double max, int bins) {
        if (bins < 1) {
            throw new IllegalArgumentException("bins must be positive: " + bins);
        }
        double range = max - min;
        double scale = range > 0 ? bins / range : 0;
        long[] counts = ParallelCount.count(values.length, bins, (from, to, c) -> {
            for (int i = from; i < to; i++) {
                int b = (int) ((values[i] - min) * scale);
                c[b < 0 ? 0 : (b >= bins ? bins - 1 : b)]++;
            }
        });
        return new Histogram(min, max, counts);
    }

    /**
     * The histogram of {@code v}'s values over [min, max] in {@code bins} bins: the same counts as
     * {@link #of} over the values, but derived from {@link Volume#histogram()} without another pass
     * when that holds one bin per integer (integral data of up to 4096 values): each of its bins is then
     * a single value, whose bin here is computed as {@link #of} would compute it.
     */
    public static Histogram of(Volume v, int bins) {
        Histogram fine = v.histogram();
        double min = v.min();
        double max = v.max();
        int n = fine.counts.length;
        boolean perInteger = v.type().isIntegral() && fine.min == min && fine.max == max && min == Math.rint(min)
                && max == Math.rint(max) && n == max - min + 1;
        if (!perInteger || bins < 1) {
            return of(v.values(), min, max, bins);
        }
        double range = max - min;
        double scale = range > 0 ? bins / range : 0;
        long[] counts = new long[bins];
        for (int k = 0; k < n; k++) {
            // the value of fine bin k is min + k, as a float sample holds it
            float value = (float) (min + k);
            int b = (int) ((value - min) * scale);
            counts[b < 0 ? 0 : (b >= bins ? bins - 1 : b)] += fine.counts[k];
        }
        return new Histogram(min, max, counts);
    }

    /** One histogram of the values of several volumes (the steps of a field) over [min, max]. */
    public static Histogram combined(java.util.List<Volume> volumes, double min, double max, int bins) {
        long[] counts = new long[bins];
        for (Volume v : volumes) {
            Histogram h = of(v.values(), min, max, bins);
            for (int b = 0; b < bins; b++) {
                counts[b] += h.counts[b];
            }
        }
        return new Histogram(min, max, counts);
    }

    /** The sum of this histogram and {@code o}, which must have the same range and bins. */
    public Histogram plus(Histogram o) {
        if (o.counts.length != counts.length || o.min != min || o.max != max) {
            throw new IllegalArgumentException("histograms of different ranges or bins");
        }
        long[] c = counts.clone();
        for (int b = 0; b < c.length; b++) {
            c[b] += o.counts[b];
        }
        return new Histogram(min, max, c);
    }

    /**
     * A sensible bin count for a value range: one bin per integer for integral data up to 4096
     * distinct values, otherwise 256.
     */
    public static int defaultBins(DataType type, double min, double max) {
        if (type.isIntegral()) {
            double n = Math.floor(max) - Math.ceil(min) + 1;
            if (n >= 1 && n <= 4096) {
                return (int) n;
            }
        }
        return 256;
    }

    public int bins() {
        return counts.length;
    }

    public long count(int bin) {
        return counts[bin];
    }

    public long maxCount() {
        return maxCount;
    }

    public double min() {
        return min;
    }

    public double max() {
        return max;
    }

    /** The value at the centre of {@code bin}. */
    public double binCentre(int bin) {
        return min + (bin + 0.5) * (max - min) / counts.length;
    }

    public long total() {
        long t = 0;
        for (long c : counts) {
            t += c;
        }
        return t;
    }
}
