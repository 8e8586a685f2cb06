package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Random;
import java.util.function.DoubleUnaryOperator;
import org.junit.jupiter.api.Test;

/** The cubic kernels' identities and the tricubic reconstruction against polynomials it must reproduce. */
class TricubicVolumeTest {
    /** A volume of n³ voxels (unit spacing) holding f at the voxel centres. */
    interface Field {
        double at(double x, double y, double z);
    }

    static Volume volumeOf(int n, Field f) {
        float[] v = new float[n * n * n];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    v[i + n * (j + n * k)] = (float) f.at(i, j, k);
                }
            }
        }
        return new Volume("field", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    @Test
    void weightsArePartitionsOfUnityAndTheBoundsConstantsAreTheirMaxima() {
        for (CubicKernel k : CubicKernel.values()) {
            double absMax = 0;
            double posDerivMax = 0;
            for (int s = 0; s <= 1000; s++) {
                double t = s / 1000.0;
                double sum = 0;
                double dsum = 0;
                double abs = 0;
                double pos = 0;
                for (int i = 0; i < 4; i++) {
                    sum += k.weight(i, t);
                    dsum += k.derivativeWeight(i, t);
                    abs += Math.abs(k.weight(i, t));
                    pos += Math.max(0, k.derivativeWeight(i, t));
                    if (k == CubicKernel.B_SPLINE) {
                        assertTrue(k.weight(i, t) >= 0, "the B-spline's weights are non-negative");
                    }
                }
                assertEquals(1, sum, 1e-12, k + " sums to one at t = " + t);
                assertEquals(0, dsum, 1e-12, k + "'s derivative sums to zero at t = " + t);
                absMax = Math.max(absMax, abs);
                posDerivMax = Math.max(posDerivMax, pos);
            }
            // the constants are the maxima (reached at t = 1/2, on the grid above)
            assertEquals(k.absoluteSum, absMax, 1e-12, k + ": max Σ|w|");
            assertEquals(k.positiveDerivativeSum, posDerivMax, 1e-12, k + ": max Σ max(w', 0)");
        }
        // the kernels' values at the knots: β³ is (1, 4, 1)/6, Catmull-Rom interpolates
        assertEquals(4 / 6.0, CubicKernel.B_SPLINE.weight(1, 0), 1e-15);
        assertEquals(1 / 6.0, CubicKernel.B_SPLINE.weight(0, 0), 1e-15);
        assertEquals(1, CubicKernel.CATMULL_ROM.weight(1, 0), 1e-15);
        assertEquals(0, CubicKernel.CATMULL_ROM.weight(0, 0), 1e-15);
    }

    @Test
    void mirrorExtensionReflectsAboutTheEndVoxels() {
        assertEquals(1, TricubicVolume.mirror(-1, 5));
        assertEquals(3, TricubicVolume.mirror(5, 5));
        assertEquals(2, TricubicVolume.mirror(6, 5));
        assertEquals(0, TricubicVolume.mirror(-1, 1));
        assertEquals(0, TricubicVolume.mirror(2, 2));
    }

    @Test
    void prefilteredBSplinePassesThroughEverySample() {
        Random rnd = new Random(7);
        int[] dims = {13, 9, 6};
        float[] v = new float[dims[0] * dims[1] * dims[2]];
        for (int i = 0; i < v.length; i++) {
            v[i] = rnd.nextFloat() * 100 - 20;
        }
        Volume vol = new Volume("noise", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
        TricubicVolume t = vol.tricubic(CubicKernel.B_SPLINE);
        TricubicVolume cr = vol.tricubic(CubicKernel.CATMULL_ROM);
        for (int k = 0; k < dims[2]; k++) {
            for (int j = 0; j < dims[1]; j++) {
                for (int i = 0; i < dims[0]; i++) {
                    assertEquals(vol.voxel(i, j, k), t.sample(i, j, k), 1e-4, "B-spline at voxel " + i + "," + j + "," + k);
                    assertEquals(vol.voxel(i, j, k), cr.sample(i, j, k), 1e-4, "Catmull-Rom at voxel " + i + "," + j + "," + k);
                }
            }
        }
    }

    /** A cubic per axis, not separable as a product only: sums and products of cubics in x, y and z. */
    private static final Field CUBIC = (x, y, z) -> {
        double u = (x - 20) / 10;
        double v = (y - 20) / 10;
        double w = (z - 20) / 10;
        return 1 + 0.5 * u - 0.7 * v * v + 0.3 * w * w * w + 0.4 * u * u * u * v * v * w - 0.2 * u * v * w + 0.6 * v * v * v * w * w;
    };

    /** ∂CUBIC/∂(x, y, z) in value units per voxel. */
    private static double[] cubicGradient(double x, double y, double z) {
        double u = (x - 20) / 10;
        double v = (y - 20) / 10;
        double w = (z - 20) / 10;
        return new double[] {
            (0.5 + 1.2 * u * u * v * v * w - 0.2 * v * w) / 10,
            (-1.4 * v + 0.8 * u * u * u * v * w - 0.2 * u * w + 1.8 * v * v * w * w) / 10,
            (0.9 * w * w + 0.4 * u * u * u * v * v - 0.2 * u * v + 1.2 * v * v * v * w) / 10};
    }

    @Test
    void prefilteredBSplineReproducesCubicsAndTheirGradientsInside() {
        Volume vol = volumeOf(40, CUBIC);
        TricubicVolume t = vol.tricubic(CubicKernel.B_SPLINE);
        Random rnd = new Random(3);
        float[] g = new float[3];
        float[] work = new float[TricubicVolume.WORK_LENGTH];
        for (int s = 0; s < 2000; s++) {
            // at least 12 voxels from a border, where the mirror extension's influence is below 10^-7
            float x = 12 + 15 * rnd.nextFloat();
            float y = 12 + 15 * rnd.nextFloat();
            float z = 12 + 15 * rnd.nextFloat();
            double exact = CUBIC.at(x, y, z);
            assertEquals(exact, t.sample(x, y, z), 2e-6, "value at " + x + "," + y + "," + z);
            assertEquals((float) t.sample(x, y, z), t.sampleWithGradient(x, y, z, g, work), 2e-6);
            double[] d = cubicGradient(x, y, z);
            for (int a = 0; a < 3; a++) {
                assertEquals(d[a], g[a], 2e-6, "gradient " + a + " at " + x + "," + y + "," + z);
            }
        }
    }

    @Test
    void catmullRomReproducesQuadraticsPerAxisButNotCubics() {
        Field quadratic = (x, y, z) -> {
            double u = (x - 10) / 5;
            double v = (y - 10) / 5;
            double w = (z - 10) / 5;
            return 2 - u + 0.5 * u * u * v * v - 0.3 * v * w * w + 0.7 * w * w;
        };
        Volume vol = volumeOf(21, quadratic);
        TricubicVolume cr = vol.tricubic(CubicKernel.CATMULL_ROM);
        Random rnd = new Random(5);
        for (int s = 0; s < 2000; s++) {
            // anywhere with its four-voxel footprint inside the grid
            float x = 1 + 18 * rnd.nextFloat();
            float y = 1 + 18 * rnd.nextFloat();
            float z = 1 + 18 * rnd.nextFloat();
            assertEquals(quadratic.at(x, y, z), cr.sample(x, y, z), 1e-5, "at " + x + "," + y + "," + z);
        }
        // a cubic it does not reproduce: its error for x³ is t (1 − t)(1 − 2t) (exact at a cell's middle)
        Volume cube = volumeOf(21, (x, y, z) -> x * x * x);
        assertEquals(10.25 * 10.25 * 10.25 + 0.09375, cube.tricubic(CubicKernel.CATMULL_ROM).sample(10.25f, 5, 5), 1e-3);
        assertEquals(10.25 * 10.25 * 10.25, cube.tricubic(CubicKernel.B_SPLINE).sample(10.25f, 5, 5), 1e-3);
    }

    @Test
    void bothReproduceALinearFieldEverywhereInside() {
        Field linear = (x, y, z) -> 3 + 0.5 * x - 0.25 * y + 0.125 * z;
        Volume vol = volumeOf(40, linear);
        Random rnd = new Random(11);
        float[] g = new float[3];
        float[] work = new float[TricubicVolume.WORK_LENGTH];
        for (CubicKernel k : CubicKernel.values()) {
            TricubicVolume t = vol.tricubic(k);
            // Catmull-Rom from the second voxel on; the mirrored B-spline coefficients from the twelfth
            float lo = k == CubicKernel.CATMULL_ROM ? 1 : 12;
            for (int s = 0; s < 1000; s++) {
                float x = lo + (39 - 2 * lo) * rnd.nextFloat();
                float y = lo + (39 - 2 * lo) * rnd.nextFloat();
                float z = lo + (39 - 2 * lo) * rnd.nextFloat();
                assertEquals(linear.at(x, y, z), t.sampleWithGradient(x, y, z, g, work), 1e-5, k + " at " + x + "," + y + "," + z);
                assertEquals(0.5, g[0], 1e-5);
                assertEquals(-0.25, g[1], 1e-5);
                assertEquals(0.125, g[2], 1e-5);
            }
        }
    }

    @Test
    void theGradientIsInWorldUnitsOnAnisotropicGrids() {
        DoubleUnaryOperator f = x -> 2 * x;
        int n = 10;
        float[] v = new float[n * n * n];
        for (int i = 0; i < v.length; i++) {
            v[i] = (float) f.applyAsDouble(i % n);
        }
        Volume vol = new Volume("ramp", DataType.FLOAT, new int[] {n, n, n}, new double[] {0.5, 2, 3}, new double[] {0, 0, 0}, v);
        float[] g = new float[3];
        vol.tricubic(CubicKernel.CATMULL_ROM).sampleWithGradient(4.3f, 4.5f, 4.7f, g, new float[TricubicVolume.WORK_LENGTH]);
        assertEquals(4, g[0], 1e-5, "2 per voxel over 0.5 world units per voxel");
        assertEquals(0, g[1], 1e-6);
        assertEquals(0, g[2], 1e-6);
    }

    @Test
    void outsideTheGridSampleAndGradientAreZero() {
        Volume vol = volumeOf(8, (x, y, z) -> 1 + x);
        float[] g = {9, 9, 9};
        TricubicVolume t = vol.tricubic(CubicKernel.B_SPLINE);
        assertEquals(0f, t.sampleWithGradient(-0.01f, 3, 3, g, new float[TricubicVolume.WORK_LENGTH]));
        assertEquals(0f, g[0]);
        assertEquals(0f, t.sample(3, 7.01f, 3));
        assertEquals(0f, t.sample(3, 3, Float.NaN));
        // the far faces are inside: the last cell at t = 1
        assertEquals(8, t.sample(7, 7, 7), 1e-4);
    }

    @Test
    void theGradientSamplerReadsEveryCornerAndNothingPastTheFaces() {
        // a linear field on 6^3: at each corner both filters give the voxel's value (the gradient there is
        // the mirror extension's, flat across the face); a hundredth of a voxel past any face, value and
        // gradient are 0
        Volume vol = volumeOf(6, (x, y, z) -> 1 + x + 2 * y + 3 * z);
        float[] work = new float[TricubicVolume.WORK_LENGTH];
        for (CubicKernel kernel : CubicKernel.values()) {
            TricubicVolume t = vol.tricubic(kernel);
            for (int c = 0; c < 8; c++) {
                int x = (c & 1) * 5;
                int y = ((c >> 1) & 1) * 5;
                int z = ((c >> 2) & 1) * 5;
                assertEquals(1 + x + 2 * y + 3 * z, t.sampleWithGradient(x, y, z, new float[3], work), 1e-4, kernel + " at corner " + c);
            }
            float[][] outside = {{-0.01f, 2, 2}, {5.01f, 2, 2}, {2, -0.01f, 2}, {2, 5.01f, 2}, {2, 2, -0.01f}, {2, 2, 5.01f}};
            for (float[] p : outside) {
                float[] g = {9, 9, 9};
                assertEquals(0f, t.sampleWithGradient(p[0], p[1], p[2], g, work), kernel + " at " + Arrays.toString(p));
                assertArrayEquals(new float[3], g, kernel + " gradient at " + Arrays.toString(p));
            }
        }
    }

    @Test
    void aReconstructionKnowsItsVolumeAndKernelAndIsKeptPerKernel() {
        Volume vol = volumeOf(4, (x, y, z) -> x);
        for (CubicKernel k : CubicKernel.values()) {
            TricubicVolume t = vol.tricubic(k);
            assertTrue(t.volume() == vol, k.toString());
            assertEquals(k, t.kernel());
            assertTrue(vol.tricubic(k) == t, "built once per kernel");
        }
    }

    @Test
    void flatAxesSampleTheirOnePlane() {
        float[] v = {1, 2, 3, 4, 5, 6};
        Volume plane = new Volume("plane", DataType.FLOAT, new int[] {3, 2, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
        for (CubicKernel k : CubicKernel.values()) {
            TricubicVolume t = plane.tricubic(k);
            assertEquals(5, t.sample(1, 1, 0), 1e-5, k.toString());
            assertEquals(0f, t.sample(1, 1, 0.5f));
        }
    }

    /** The block of {@code b} whose cells hold the point (x, y, z) of a grid of {@code dims}: its cell clamped to the last. */
    private static int blockOf(BlockBounds b, int[] dims, float x, float y, float z) {
        return (Math.min((int) x, dims[0] - 2) >> BlockBounds.SHIFT)
                + b.blocksX() * ((Math.min((int) y, dims[1] - 2) >> BlockBounds.SHIFT)
                + b.blocksY() * (Math.min((int) z, dims[2] - 2) >> BlockBounds.SHIFT));
    }

    /** Every sample (and gradient magnitude) at random points of a block lies within that block's bounds. */
    @Test
    void blockBoundsHoldEverySampleIncludingTheOvershoot() {
        Random rnd = new Random(13);
        int[] dims = {23, 17, 14};
        float[] v = new float[dims[0] * dims[1] * dims[2]];
        for (int i = 0; i < v.length; i++) {
            // sparse spikes on zero: the worst case for ringing and for the footprint's reach
            v[i] = rnd.nextInt(12) == 0 ? 1000 * rnd.nextFloat() : 0;
        }
        Volume vol = new Volume("spikes", DataType.FLOAT, dims, new double[] {1, 0.7, 1.3}, new double[] {0, 0, 0}, v);
        float[] g = new float[3];
        float[] work = new float[TricubicVolume.WORK_LENGTH];
        for (CubicKernel k : CubicKernel.values()) {
            TricubicVolume t = vol.tricubic(k);
            BlockBounds b = t.blockBounds();
            float[] gmax = t.blockMaxGradient();
            boolean overshoots = false;
            for (int s = 0; s < 200_000; s++) {
                float x = (dims[0] - 1) * rnd.nextFloat();
                float y = (dims[1] - 1) * rnd.nextFloat();
                float z = (dims[2] - 1) * rnd.nextFloat();
                int cell = blockOf(b, dims, x, y, z);
                float f = t.sampleWithGradient(x, y, z, g, work);
                overshoots |= f < 0;
                assertTrue(b.lower()[cell] <= f && f <= b.upper()[cell], k + ": " + f + " outside block bounds");
                assertTrue(f <= b.upper(b.levels() - 1)[0], "the ceiling bounds every sample");
                float m = (float) Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
                assertTrue(m <= gmax[cell], k + ": gradient " + m + " above its bound " + gmax[cell]);
            }
            assertTrue(overshoots, k + ": spikes on zero ring below zero (prefiltered B-spline and Catmull-Rom alike)");
        }
    }

    /**
     * A constant 1e9 (a float whose ulp is 64): its bounds' ranges collapse onto the value, and the weights'
     * sum, 1 only up to float rounding, puts samples some ulps off it; the rounding slack must cover them.
     */
    @Test
    void theBoundsOfAConstantFieldHoldItsSamplesRoundingIncluded() {
        float c = 1e9f;
        Volume vol = volumeOf(9, (x, y, z) -> c);
        Random rnd = new Random(3);
        for (CubicKernel k : CubicKernel.values()) {
            TricubicVolume t = vol.tricubic(k);
            BlockBounds b = t.blockBounds();
            boolean offTheValue = false;
            for (int s = 0; s < 20_000; s++) {
                float x = 8 * rnd.nextFloat();
                float y = 8 * rnd.nextFloat();
                float z = 8 * rnd.nextFloat();
                int cell = blockOf(b, vol.dims(), x, y, z);
                float f = t.sample(x, y, z);
                offTheValue |= f != c;
                assertTrue(b.lower()[cell] <= f && f <= b.upper()[cell], k + ": " + f + " outside [" + b.lower()[cell] + ", " + b.upper()[cell] + "]");
            }
            assertTrue(offTheValue, k + ": some samples round off the constant");
        }
    }

    @Test
    void thePrefiltersRingingIntoAZeroBackgroundEndsInExactZerosNotSubnormals() {
        int n = 120;
        float[] v = new float[n * 4 * 4];
        v[0] = 255;
        Volume line = new Volume("spike", DataType.FLOAT, new int[] {n, 4, 4}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
        TricubicVolume t = line.tricubic(CubicKernel.B_SPLINE);
        assertTrue(t.sample(10.5f, 1, 1) != 0f, "the ringing is there near the spike");
        for (float x = 60; x <= n - 1; x += 0.25f) {
            assertEquals(0f, t.sample(x, 1.5f, 1.5f), "exactly zero far away, at " + x);
        }
    }
}
