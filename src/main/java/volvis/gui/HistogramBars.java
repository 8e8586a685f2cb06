package volvis.gui;

import volvis.tf.DefaultTransferFunctions;
import volvis.volume.Histogram;

/**
 * A histogram as the 1D editor draws it: at most one bar per {@code minPixels} pixels, so that a CT's
 * one-per-integer bins (many of them empty, drawn as one-pixel spikes) merge into bars the width of
 * the editor can show; consecutive bins are summed, and sparse values get bars as wide as their gaps. Bars holding more than
 * {@link DefaultTransferFunctions#SPIKE_SHARE} of the voxels are spikes (background, a constant
 * medium): the linear scale tops out at the largest other bar, so that a spike does not flatten the
 * rest, and the spikes are drawn clipped.
 */
final class HistogramBars {
    final double lo;
    final double width;
    final long[] counts;
    final boolean[] spike;
    final long linearTop;
    final long maxCount;
    final boolean clipped;

    private HistogramBars(double lo, double width, long[] counts) {
        this.lo = lo;
        this.width = width;
        this.counts = counts;
        long total = 0;
        long max = 0;
        for (long c : counts) {
            total += c;
            max = Math.max(max, c);
        }
        spike = new boolean[counts.length];
        long top = 0;
        boolean any = false;
        for (int b = 0; b < counts.length; b++) {
            spike[b] = counts[b] > DefaultTransferFunctions.SPIKE_SHARE * total;
            if (!spike[b]) {
                top = Math.max(top, counts[b]);
            }
            any |= spike[b];
        }
        maxCount = max;
        linearTop = top > 0 ? top : max;
        clipped = any && max > linearTop;
    }

    /**
     * Bars of {@code h} for a plot {@code pixelsAcrossHistogram} wide: at least {@code minPixels} a bar,
     * and, for sparse data (a CT rescaled to a few dozen values spread over 2000 integer bins), as wide
     * as the mean gap between the values, each value in the middle of its bar.
     */
    static HistogramBars of(Histogram h, double pixelsAcrossHistogram, int minPixels) {
        int bins = h.bins();
        int most = Math.max(1, (int) (pixelsAcrossHistogram / Math.max(1, minPixels)));
        double group = Math.max(1, Math.ceil(bins / (double) most));
        int first = -1;
        int last = -1;
        int occupied = 0;
        for (int b = 0; b < bins; b++) {
            if (h.count(b) > 0) {
                first = first < 0 ? b : first;
                last = b;
                occupied++;
            }
        }
        double offset = 0;
        if (occupied > 1 && occupied < 0.5 * (last - first + 1)) {
            group = Math.max(group, (last - first) / (double) (occupied - 1));
            offset = first - group / 2;
        }
        int n = (int) Math.floor((bins - 1 - offset) / group) + 1;
        long[] c = new long[n];
        for (int b = 0; b < bins; b++) {
            c[(int) Math.floor((b - offset) / group)] += h.count(b);
        }
        double binWidth = (h.max() - h.min()) / bins;
        return new HistogramBars(h.min() + offset * binWidth, binWidth * group, c);
    }

    int size() {
        return counts.length;
    }

    double start(int bar) {
        return lo + bar * width;
    }

    /** The bar holding {@code value}, or −1 outside. */
    int barAt(double value) {
        if (!(width > 0)) {
            return counts.length > 0 ? 0 : -1;
        }
        int b = (int) Math.floor((value - lo) / width);
        return b >= 0 && b < counts.length ? b : (b == counts.length && value <= lo + counts.length * width ? b - 1 : -1);
    }

    /** The height of bar {@code b} as a fraction of the plot's, at most 1. */
    double height(int b, boolean log) {
        long c = counts[b];
        if (c == 0) {
            return 0;
        }
        if (log) {
            return Math.log1p((double) c) / Math.log1p((double) maxCount);
        }
        return Math.min(1, c / (double) linearTop);
    }
}
