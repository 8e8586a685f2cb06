package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.GradientVolume;
import volvis.volume.Histogram;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/** Transfer functions chosen from the data: spikes set aside, percentiles of the rest, the sharpest boundary. */
class DefaultTransferFunctionsTest {
    private static Histogram histogram(float[] v) {
        float lo = Float.POSITIVE_INFINITY;
        float hi = Float.NEGATIVE_INFINITY;
        for (float x : v) {
            lo = Math.min(lo, x);
            hi = Math.max(hi, x);
        }
        return Histogram.of(v, lo, hi, 256);
    }

    @Test
    void aBackgroundSpikeIsSetAsideAndTheRampSpansThePercentilesOfTheRest() {
        // 80 % background at 0, the rest uniform on [100, 200]
        float[] v = new float[100_000];
        Random rnd = new Random(1);
        for (int i = 0; i < v.length; i++) {
            v[i] = i % 5 == 0 ? 100 + 100 * rnd.nextFloat() : 0;
        }
        double[] r = DefaultTransferFunctions.interestingRange(histogram(v));
        // the 2nd and 99.5th percentiles of uniform [100, 200], to within a bin (200 / 256)
        assertEquals(102, r[0], 1.0);
        assertEquals(199.5, r[1], 1.0);
    }

    @Test
    void aVolumeFractionsZeroAndOneSpikesAreBothSetAside() {
        // 45 % at 0, 45 % at 1, an interface of values in between
        float[] v = new float[100_000];
        Random rnd = new Random(2);
        for (int i = 0; i < v.length; i++) {
            int k = i % 20;
            v[i] = k < 9 ? 0 : k < 18 ? 1 : rnd.nextFloat();
        }
        double[] r = DefaultTransferFunctions.interestingRange(histogram(v));
        assertTrue(r[0] > 0.005 && r[0] < 0.05, "low end inside the interface: " + r[0]);
        assertTrue(r[1] > 0.95 && r[1] < 0.999, "high end inside the interface: " + r[1]);
    }

    @Test
    void aConstantFieldRampsUpToItsValue() {
        float[] v = new float[1000];
        java.util.Arrays.fill(v, 7);
        double[] r = DefaultTransferFunctions.interestingRange(Histogram.of(v, 7, 7, 1));
        assertEquals(6, r[0]);
        assertEquals(7, r[1]);
        TransferFunction tf = DefaultTransferFunctions.oneD(Histogram.of(v, 7, 7, 1), 10);
        assertEquals(DefaultTransferFunctions.topOpacity(10), tf.evaluate(7).a(), 1e-9, "the constant shows");
    }

    @Test
    void topOpacityLetsATenthThroughAlongThePath() {
        for (double path : new double[] {4, 16, 100}) {
            double a = DefaultTransferFunctions.topOpacity(path);
            assertEquals(0.1, Math.pow(1 - a, path), 1e-9, "path " + path);
        }
        assertEquals(0.5, DefaultTransferFunctions.topOpacity(0.5), "capped for tiny volumes");
    }

    @Test
    void theOneDDefaultIsTransparentBelowTheRampAndRisesThroughIt() {
        float[] v = new float[20_000];
        for (int i = 0; i < v.length; i++) {
            v[i] = i % 2 == 0 ? 0 : 50 + (i % 100);
        }
        Histogram h = histogram(v);
        TransferFunction tf = DefaultTransferFunctions.oneD(h, 20);
        double[] r = DefaultTransferFunctions.interestingRange(h);
        assertEquals(0, tf.evaluate(0).a(), "background transparent");
        assertEquals(0, tf.evaluate(r[0]).a(), 1e-9);
        double prev = -1;
        for (int k = 0; k <= 10; k++) {
            double a = tf.evaluate(r[0] + k * (r[1] - r[0]) / 10).a();
            assertTrue(a >= prev - 1e-12, "opacity does not fall through the ramp");
            prev = a;
        }
        assertEquals(DefaultTransferFunctions.topOpacity(20), tf.evaluate(r[1]).a(), 1e-6);
    }

    @Test
    void theTwoDWidgetSitsOnTheSharpestBoundaryTwoVoxelsWide() {
        // a ball of 200 with a sharp edge beside a ball of 100 with a soft edge, in 0
        int n = 48;
        float[] v = new float[n * n * n];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    double a = Math.sqrt((i - 14) * (i - 14) + (j - 24) * (j - 24) + (k - 24) * (k - 24));
                    double b = Math.sqrt((i - 34) * (i - 34) + (j - 24) * (j - 24) + (k - 24) * (k - 24));
                    double sharp = 200 / (1 + Math.exp((a - 9) * 3));
                    double soft = 100 / (1 + Math.exp((b - 9) / 3));
                    v[i + n * (j + n * k)] = (float) (sharp + soft);
                }
            }
        }
        Volume vol = new Volume("balls", DataType.FLOAT, new int[] {n, n, n}, new double[] {0.5, 0.5, 0.5}, new double[] {0, 0, 0}, v);
        GradientVolume g = GradientVolume.of(vol);
        TransferFunction2D t = DefaultTransferFunctions.twoD(g, JointHistogram.of(g, 256, 128), vol.histogram(), 0.5);
        TriangleWidget w = t.widget(0);
        assertEquals(1.0, w.radius(), 1e-12, "two voxels of 0.5");
        // the sharp edge runs from 0 to 200, the soft one from 0 to 100; the sharpest gradients lie inside the sharp one
        assertTrue(w.baseIntensity() > 100 && w.baseIntensity() < 190, "on the sharp edge: " + w.baseIntensity());
    }
}
