package volvis.volume;

/**
 * Counts of voxels over (value, gradient magnitude): {@code valueBins} equal bins over the volume's
 * [min, max] and {@code gradientBins} over [0, max |∇f|]. The backdrop of the 2D transfer-function
 * editor, where boundaries between materials show as arches (Kindlmann and Durkin 1998).
 */
public final class JointHistogram {
    private final int valueBins;
    private final int gradientBins;
    private final double minValue;
    private final double maxValue;
    private final double maxGradient;
    private final long[] counts;
    private final long maxCount;

    private JointHistogram(int valueBins, int gradientBins, double minValue, double maxValue, double maxGradient, long[] counts) {
        this.valueBins = valueBins;
        this.gradientBins = gradientBins;
        this.minValue = minValue;
        this.maxValue = maxValue;
        this.maxGradient = maxGradient;
        this.counts = counts;
        long m = 0;
        for (long c : counts) {
            m = Math.max(m, c);
        }
        this.maxCount = m;
    }

    /** The joint histogram of {@code g}'s volume and gradient magnitudes, counted on all cores. */
    public static JointHistogram of(GradientVolume g, int valueBins, int gradientBins) {
        Volume v = g.volume();
        float[] values = v.values();
        double lo = v.min();
        double hi = v.max();
        double vs = hi > lo ? valueBins / (hi - lo) : 0;
        double gmax = g.maxMagnitude();
        double gs = gmax > 0 ? gradientBins / gmax : 0;
        long[] counts = ParallelCount.count(values.length, valueBins * gradientBins, (from, to, c) -> {
            for (int i = from; i < to; i++) {
                int a = (int) ((values[i] - lo) * vs);
                int b = (int) (g.magnitudeAt(i) * gs);
                a = a < 0 ? 0 : (a >= valueBins ? valueBins - 1 : a);
                b = b < 0 ? 0 : (b >= gradientBins ? gradientBins - 1 : b);
                c[b * valueBins + a]++;
            }
        });
        return new JointHistogram(valueBins, gradientBins, lo, hi, gmax, counts);
    }

    public int valueBins() {
        return valueBins;
    }

    public int gradientBins() {
        return gradientBins;
    }

    public double minValue() {
        return minValue;
    }

    public double maxValue() {
        return maxValue;
    }

    public double maxGradient() {
        return maxGradient;
    }

    /** Voxels in value bin {@code a} and gradient bin {@code b}. */
    public long count(int a, int b) {
        return counts[b * valueBins + a];
    }

    public long maxCount() {
        return maxCount;
    }
}
