package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.GradientVolume;
import volvis.volume.Grid;
import volvis.volume.Histogram;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * The data-driven defaults on histograms whose percentiles can be worked out by hand: every bin's count
 * is chosen, so the expected range follows from the definition (percentiles of the values outside the
 * spikes, linear inside a bin) and not from a run of the code.
 */
class DefaultTransferFunctionsAnalyticTest {
    /** A histogram over [lo, hi] with {@code counts.length} bins holding exactly {@code counts}. */
    static Histogram withCounts(double lo, double hi, long... counts) {
        int n = 0;
        for (long c : counts) {
            n += (int) c;
        }
        float[] v = new float[n];
        double w = (hi - lo) / counts.length;
        int k = 0;
        for (int b = 0; b < counts.length; b++) {
            for (long c = 0; c < counts[b]; c++) {
                v[k++] = (float) (lo + (b + 0.5) * w);
            }
        }
        Histogram h = Histogram.of(v, lo, hi, counts.length);
        for (int b = 0; b < counts.length; b++) {
            assertEquals(counts[b], h.count(b), "test histogram, bin " + b);
        }
        return h;
    }

    private static long[] filled(int bins, long count) {
        long[] c = new long[bins];
        Arrays.fill(c, count);
        return c;
    }

    @Test
    void aUniformHistogramRampsFromItsSecondToItsNinetyNinePointFifthPercentile() {
        // 100 bins of 1 over [10, 110], 10 values a bin: the 2nd percentile is the top of bin 1 (12), the
        // 99.5th half-way through the last bin (109.5)
        double[] r = DefaultTransferFunctions.interestingRange(withCounts(10, 110, filled(100, 10)));
        assertEquals(12, r[0], 1e-9);
        assertEquals(109.5, r[1], 1e-9);
    }

    @Test
    void aBinOfExactlyATenthIsNoSpike() {
        // ten bins of a tenth each: none is a spike (more than a tenth is), so the percentiles of all values
        double[] r = DefaultTransferFunctions.interestingRange(withCounts(-5, 5, filled(10, 10)));
        assertEquals(-5 + 0.2, r[0], 1e-9);
        assertEquals(5 - 0.05, r[1], 1e-9);
    }

    @Test
    void aPercentileReachedJustBeforeASpikeStaysBelowTheSpike() {
        // rest = 100: the 2nd percentile (2 values) is reached at the top of bin 0; bin 1 is a spike
        long[] c = new long[100];
        c[0] = 2;
        c[1] = 1000;
        for (int b = 2; b < 100; b++) {
            c[b] = 1;
        }
        double[] r = DefaultTransferFunctions.interestingRange(withCounts(0, 100, c));
        assertEquals(1, r[0], 1e-9, "the top of bin 0, not the bottom of bin 2 past the spike");
        assertEquals(99.5, r[1], 1e-9);

        // rest = 200: the 99.5th percentile (199 values) is reached at the top of bin 97; bin 98 is a spike
        long[] d = new long[100];
        for (int b = 0; b < 97; b++) {
            d[b] = 2;
        }
        d[97] = 5;
        d[98] = 1000;
        d[99] = 1;
        double[] s = DefaultTransferFunctions.interestingRange(withCounts(0, 100, d));
        assertEquals(98, s[1], 1e-9, "the top of bin 97, not the bottom of bin 99 past the spike");
        assertEquals(2, s[0], 1e-9, "4 of 200 values: the top of bin 1");
    }

    @Test
    void aRestOfATenthOfAPerMilleStillGetsItsPercentilesBelowThatTheWholeRange() {
        // total 100000: a rest of exactly 100 (0.1 %) is enough for percentiles, a rest of 50 is not
        long[] c = new long[100];
        c[0] = 99_900;
        for (int b = 50; b < 100; b++) {
            c[b] = 2;
        }
        double[] r = DefaultTransferFunctions.interestingRange(withCounts(0, 100, c));
        assertEquals(51, r[0], 1e-9, "2 of 100 values: the top of bin 50");
        assertEquals(99.75, r[1], 1e-9, "99.5 of 100: three quarters into bin 99");

        long[] d = new long[100];
        d[0] = 99_950;
        for (int b = 50; b < 100; b++) {
            d[b] = 1;
        }
        assertArrayEquals(new double[] {0, 100}, DefaultTransferFunctions.interestingRange(withCounts(0, 100, d)), 1e-12);
    }

    @Test
    void theOneDRampHasItsColoursAndOpacitiesAtTheStatedFractions() {
        Histogram h = withCounts(10, 110, filled(100, 10));
        double top = DefaultTransferFunctions.topOpacity(20);
        TransferFunction tf = DefaultTransferFunctions.oneD(h, 20);
        double lo = 12;
        double span = 109.5 - 12;
        assertEquals(new TFColor(0, 0, 0, 0), tf.evaluate(10), "transparent black below the ramp");
        assertEquals(new TFColor(0.75, 0.35, 0.2, 0), tf.evaluate(lo));
        assertColor(new TFColor(0.95, 0.55, 0.3, 0.3 * top), tf.evaluate(lo + 0.25 * span));
        assertColor(new TFColor(1.0, 0.8, 0.5, 0.65 * top), tf.evaluate(lo + 0.6 * span));
        assertColor(new TFColor(1, 1, 0.9, top), tf.evaluate(109.5));
        assertColor(new TFColor(1, 1, 0.9, top), tf.evaluate(110));
        // the control points, and so the renderer's table, span the data's whole range
        assertEquals(10, tf.point(0).value(), 1e-12);
        assertEquals(110, tf.point(tf.size() - 1).value(), 1e-12);
        assertEquals(10f, tf.table().lo, 1e-6f);
        assertEquals((TransferFunction.TABLE_SIZE - 1) / 100.0, tf.table().scale, 1e-3);
    }

    @Test
    void aFieldOfTwoSpikesRampsOverItsWholeRangeFromTheRampsFirstColour() {
        // a volume fraction: half 0, half 1, nothing between; no values to take percentiles of
        long[] c = new long[10];
        c[0] = 500;
        c[9] = 500;
        Histogram h = withCounts(0, 1, c);
        assertArrayEquals(new double[] {0, 1}, DefaultTransferFunctions.interestingRange(h), 1e-12);
        TransferFunction tf = DefaultTransferFunctions.oneD(h, 4);
        assertEquals(new TFColor(0.75, 0.35, 0.2, 0), tf.evaluate(0), "the ramp starts at the minimum, no black point before it");
        assertEquals(4, tf.size());
    }

    @Test
    void theOneArgumentDefaultIsTheOneForAPathOfSixteenUnits() {
        Histogram h = withCounts(10, 110, filled(100, 10));
        assertEquals(DefaultTransferFunctions.topOpacity(16), DefaultTransferFunctions.oneD(h).evaluate(110).a(), 1e-12);
        assertEquals(DefaultTransferFunctions.oneD(h, 16).points(), DefaultTransferFunctions.oneD(h).points());
    }

    @Test
    void thePathIsAQuarterOfTheBoxDiagonalInOpacityUnits() {
        // a 3 x 4 x 12 box (dims 4, 5, 13 at spacing 1) off the origin: diagonal 13
        Grid g = Grid.of(new int[] {4, 5, 13}, new double[] {1, 1, 1}, new double[] {10, 20, 30});
        assertEquals(13 / 4.0, DefaultTransferFunctions.path(g, 1), 1e-12);
        assertEquals(13 / 4.0 / 0.5, DefaultTransferFunctions.path(g, 0.5), 1e-12);
    }

    /**
     * The 2D default's contract, checked against the joint histogram it is given: the widget sits at the
     * centre of the value bin, inside the 1D default's range, whose voxels have the largest mean gradient
     * magnitude (bins of too few voxels aside).
     */
    @Test
    void theTwoDWidgetSitsOnTheValueBinOfLargestMeanGradientInsideTheRange() {
        // values 1000 + x^2 / 2 along x (so the gradient grows with the value), constant in y and z,
        // plus an outlier run of high values that the range leaves out
        int nx = 40;
        int ny = 4;
        int nz = 4;
        float[] v = new float[nx * ny * nz];
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    v[i + nx * (j + ny * k)] = (float) (1000 + 0.5 * i * i);
                }
            }
        }
        Volume vol = new Volume("parabola", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {0.5, 0.5, 0.5},
                new double[] {3, 4, 5}, v);
        GradientVolume g = GradientVolume.of(vol);
        JointHistogram jh = JointHistogram.of(g, 64, 32);
        Histogram h = vol.histogram();
        double[] range = DefaultTransferFunctions.interestingRange(h);

        double width = (jh.maxValue() - jh.minValue()) / jh.valueBins();
        double gWidth = jh.maxGradient() / jh.gradientBins();
        int best = -1;
        double bestMean = -1;
        for (int a = 0; a < jh.valueBins(); a++) {
            double centre = jh.minValue() + (a + 0.5) * width;
            long n = 0;
            double sum = 0;
            for (int b = 0; b < jh.gradientBins(); b++) {
                n += jh.count(a, b);
                sum += jh.count(a, b) * (b + 0.5) * gWidth;
            }
            if (centre >= range[0] && centre <= range[1] && n > 0 && sum / n > bestMean) {
                best = a;
                bestMean = sum / n;
            }
        }
        assertTrue(best > 0, "the test field has a best bin");
        TriangleWidget w = DefaultTransferFunctions.twoD(g, jh, h, 0.5).widget(0);
        assertEquals(jh.minValue() + (best + 0.5) * width, w.baseIntensity(), 1e-9);
        assertEquals(1.0, w.radius(), 1e-12);
        // the steepest part of a parabola is its top, so the widget lies in the upper part of the range
        assertTrue(w.baseIntensity() > range[0] + 0.5 * (range[1] - range[0]), "upper half: " + w.baseIntensity());
        assertTrue(w.baseIntensity() <= range[1], "inside the range: " + w.baseIntensity());
    }

    /** The step on 24^3 voxels at x = 12, with the one voxel (12, 12, 12) on it at 500. */
    private static Volume loneVoxelOnAStep() {
        float[] v = step(24, 24, 12);
        v[12 + 24 * (12 + 24 * 12)] = 500;
        return stepVolume(v, 24, 24);
    }

    /** {@code v} as a float volume of n x m x m voxels of unit spacing. */
    private static Volume stepVolume(float[] v, int n, int m) {
        return new Volume("step", DataType.FLOAT, new int[] {n, m, m}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    /** A step from 0 to 1000 along x at {@code step}, on an n x m x m grid of unit spacing. */
    private static float[] step(int n, int m, int step) {
        float[] v = new float[n * m * m];
        for (int k = 0; k < m; k++) {
            for (int j = 0; j < m; j++) {
                for (int i = step; i < n; i++) {
                    v[i + n * (j + m * k)] = 1000;
                }
            }
        }
        return v;
    }

    @Test
    void onAStepTheWidgetTakesTheSideWhoseVoxelsAreOnAverageSharper() {
        // 0 for x < 6, 1000 from x = 6 on: both values are spikes, so the range is all of [0, 1000]; the
        // two columns beside the step have |grad f| = 500, and a sixth of the 0 voxels is there against an
        // eighteenth of the 1000 voxels, so the lowest value bin has the largest mean gradient
        Volume vol = stepVolume(step(24, 4, 6), 24, 4);
        GradientVolume g = GradientVolume.of(vol);
        JointHistogram jh = JointHistogram.of(g, 256, 128);
        TriangleWidget w = DefaultTransferFunctions.twoD(g, jh, vol.histogram(), 1).widget(0);
        assertEquals(0.5 * 1000 / 256, w.baseIntensity(), 1e-9, "the centre of the lowest value bin");
        assertEquals(2, w.radius(), 1e-12);
    }

    @Test
    void aLoneVoxelOfItsOwnValueIsNoiseNotTheBoundary() {
        // the same step on 24^3 voxels, with one voxel on the step at 500: its value bin holds one voxel
        // (under 1e-4 of 13824) whose gradient (500) beats every other bin's mean
        Volume vol = loneVoxelOnAStep();
        GradientVolume g = GradientVolume.of(vol);
        TriangleWidget w = DefaultTransferFunctions.twoD(g, JointHistogram.of(g, 256, 128), vol.histogram(), 1).widget(0);
        assertTrue(Math.abs(w.baseIntensity() - 500) > 100, "not on the lone voxel: " + w.baseIntensity());
    }

    /** The mean gradient of value bin {@code a} of {@code jh}, as the 2D default weighs it. */
    private static double meanGradient(JointHistogram jh, int a) {
        double gWidth = jh.maxGradient() / jh.gradientBins();
        long n = 0;
        double sum = 0;
        for (int b = 0; b < jh.gradientBins(); b++) {
            n += jh.count(a, b);
            sum += jh.count(a, b) * (b + 0.5) * gWidth;
        }
        return sum / n;
    }

    @Test
    void aBinCentredOnEitherEndOfTheRangeIsInsideIt() {
        // the step's sharpest bin is the lowest, centred at 1000 / 512 = 1.953125 (a binary fraction); a
        // histogram of one value c gives the range [c - 1, c], so c chooses which end sits on that centre
        Volume vol = stepVolume(step(24, 4, 6), 24, 4);
        GradientVolume g = GradientVolume.of(vol);
        JointHistogram jh = JointHistogram.of(g, 256, 128);
        double centre = 0.5 * 1000 / 256;
        for (double c : new double[] {centre, centre + 1}) {
            Histogram one = Histogram.of(new float[] {(float) c, (float) c}, c, c, 16);
            double[] r = DefaultTransferFunctions.interestingRange(one);
            assertTrue(r[0] == centre || r[1] == centre, "an end on the centre: " + Arrays.toString(r));
            TriangleWidget w = DefaultTransferFunctions.twoD(g, jh, one, 1).widget(0);
            assertEquals(centre, w.baseIntensity(), 0, "the bin on the range's end " + Arrays.toString(r));
        }
    }

    @Test
    void aConstantVolumeOfAnyMagnitudeShowsItsOneValue() {
        // a ramp a unit wide below the value, or 2^-16 of it from 2^16 up, so that in floats (the renderer's table) the
        // ramp keeps a width past 2^24, where value - 1 rounds back to the value
        for (double c : new double[] {0, 1, -5, 65536, 2e7, -3e9, 1e30, -1e30}) {
            Histogram one = Histogram.of(new float[] {(float) c, (float) c}, (float) c, (float) c, 16);
            double[] r = DefaultTransferFunctions.interestingRange(one);
            assertEquals((float) c, r[1], 0, "the value is the top");
            assertEquals(Math.max(1, Math.abs(c) * 0x1p-16), r[1] - r[0], 1e-9 * Math.max(1, Math.abs(c)), "the ramp " + c);
            assertTrue((float) r[0] < (float) r[1], "a ramp in floats: " + Arrays.toString(r));
            TransferFunction.Table t = DefaultTransferFunctions.oneD(one, 10).table();
            assertTrue(t.a[t.index((float) c)] > 0, "the value shows: " + c);
        }
    }

    @Test
    void withNoBinInTheRangeTheWidgetSitsInTheRangesMiddle() {
        // the range [4, 5] holds no bin centre of the step's joint histogram (1.95, 5.86, ...)
        Volume vol = stepVolume(step(24, 4, 6), 24, 4);
        GradientVolume g = GradientVolume.of(vol);
        Histogram one = Histogram.of(new float[] {5, 5}, 5, 5, 16);
        TriangleWidget w = DefaultTransferFunctions.twoD(g, JointHistogram.of(g, 256, 128), one, 1).widget(0);
        assertEquals(4.5, w.baseIntensity(), 0);
    }

    @Test
    void aBinOfExactlyATenThousandthOfTheVoxelsCounts() {
        // the lone voxel at 500 of aLoneVoxelOfItsOwnValueIsNoiseNotTheBoundary, weighed against a
        // histogram of 10 000 values spread over [0, 1000]: its one voxel is exactly 1e-4 of them, enough
        GradientVolume g = GradientVolume.of(loneVoxelOnAStep());
        JointHistogram jh = JointHistogram.of(g, 256, 128);
        float[] spread = new float[10_000];
        for (int i = 0; i < spread.length; i++) {
            spread[i] = i / 10f;
        }
        Histogram h = Histogram.of(spread, 0, 1000, 100);
        assertEquals(1, 1e-4 * h.total(), 0);
        TriangleWidget w = DefaultTransferFunctions.twoD(g, jh, h, 1).widget(0);
        double width = (jh.maxValue() - jh.minValue()) / jh.valueBins();
        int bin = (int) ((500 - jh.minValue()) / width);
        assertEquals(jh.minValue() + (bin + 0.5) * width, w.baseIntensity(), 1e-9, "on the lone voxel's bin");
        // one more value in the histogram and the voxel is under the share; the range excludes the bins
        // of 0 and 1000, so no bin is left and the widget goes to the middle of the range
        Histogram more = Histogram.of(Arrays.copyOf(spread, 10_001), 0, 1000, 100);
        double[] r = DefaultTransferFunctions.interestingRange(more);
        assertTrue(r[0] > width && r[1] < 1000 - width, "the range leaves out the end bins: " + Arrays.toString(r));
        TriangleWidget w2 = DefaultTransferFunctions.twoD(g, jh, more, 1).widget(0);
        assertEquals(0.5 * (r[0] + r[1]), w2.baseIntensity(), 0, "the middle of the range");
    }

    @Test
    void ofTwoBinsEquallySharpTheLowerValueIsTaken() {
        // a step from 0 to 1000 half way along x: both sides hold as many voxels with as large a gradient
        Volume vol = stepVolume(step(24, 4, 12), 24, 4);
        GradientVolume g = GradientVolume.of(vol);
        JointHistogram jh = JointHistogram.of(g, 256, 128);
        assertEquals(meanGradient(jh, 0), meanGradient(jh, 255), 0, "a tie");
        TriangleWidget w = DefaultTransferFunctions.twoD(g, jh, vol.histogram(), 1).widget(0);
        assertEquals(0.5 * 1000 / 256, w.baseIntensity(), 1e-9, "the centre of the lowest value bin");
    }

    private static void assertColor(TFColor expected, TFColor actual) {
        assertEquals(expected.r(), actual.r(), 1e-9, "r");
        assertEquals(expected.g(), actual.g(), 1e-9, "g");
        assertEquals(expected.b(), actual.b(), 1e-9, "b");
        assertEquals(expected.a(), actual.a(), 1e-9, "a");
    }
}
