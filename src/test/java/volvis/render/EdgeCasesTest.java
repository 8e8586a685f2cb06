package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;
import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * The renderer and its camera where the arithmetic meets an edge: rays exactly parallel to a face, a
 * sheet seen exactly edge-on, the smallest image, OpenGL's depth mapping, arguments at their limits.
 */
class EdgeCasesTest {
    private static final int OPAQUE_BLACK = 0xFF000000;

    /** An 11 x 11 x 11 box of value 200 with one axis squashed to a single voxel, at the origin. */
    private static Volume sheet(int flatAxis) {
        int[] dims = {11, 11, 11};
        dims[flatAxis] = 1;
        float[] v = new float[dims[0] * dims[1] * dims[2]];
        java.util.Arrays.fill(v, 200f);
        return new Volume("sheet", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    /**
     * An axis-aligned camera whose centre column (axis 0, 2) or centre row (axis 1) of an odd-sized
     * image has rays with exactly zero component along {@code flatAxis}, starting {@code offset} from
     * the sheet's plane.
     */
    private static Camera edgeOn(int flatAxis, double offset) {
        double c = 5;
        double[] eye;
        double[] centre;
        if (flatAxis == 2) {
            // look along −x: the centre column has no z component
            eye = new double[] {60, c, offset};
            centre = new double[] {c, c, offset};
        } else {
            // look along −z: the centre column has no x component, the centre row no y component
            eye = new double[] {c, c, 60};
            centre = new double[] {c, c, 0};
            eye[flatAxis] = offset;
            centre[flatAxis] = offset;
        }
        return Camera.lookAt(eye, centre, new double[] {0, 1, 0}, 30, 1);
    }

    private static boolean onLine(int flatAxis, int x, int y, int size) {
        return flatAxis == 1 ? y == size / 2 : x == size / 2;
    }

    @Test
    void aSheetSeenExactlyEdgeOnIsALineAndRaysBesideItStayBlack() {
        int size = 41;
        TransferFunction grey = TransferFunction.greyRamp(0, 200);
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (int axis = 0; axis < 3; axis++) {
                Volume v = sheet(axis);
                Scene scene = RenderTestSupport.scene(v, grey, false);
                RenderSettings s = RenderSettings.builder().mode(RenderMode.MIP).build();
                RenderResult in = r.render(scene, edgeOn(axis, 0), size, size, s);
                int lit = 0;
                for (int y = 0; y < size; y++) {
                    for (int x = 0; x < size; x++) {
                        int p = in.pixel(x, y);
                        if (onLine(axis, x, y, size)) {
                            lit += p == 0xFFFFFFFF ? 1 : 0;
                        } else {
                            assertEquals(OPAQUE_BLACK, p, "off the line at " + x + ", " + y + " (sheet flat along " + axis + ")");
                        }
                    }
                }
                // the 11 voxels of the sheet's extent span several rows (or columns) of the line
                assertTrue(lit > 3, "the sheet flat along " + axis + " seen edge-on lights its line: " + lit);
                // rays parallel to the sheet's plane but beside it miss it, and are opaque black
                for (double off : new double[] {-0.5, 0.5}) {
                    RenderResult beside = r.render(scene, edgeOn(axis, off), size, size, s);
                    for (int p : beside.argb()) {
                        assertEquals(OPAQUE_BLACK, p, "beside the sheet flat along " + axis + " by " + off);
                    }
                }
            }
        }
    }

    /** A ball of radius 9 in a 24³ grid whose values fall off as 300 − 20 d, times {@code scale}. */
    private static Volume ball(float scale) {
        int n = 24;
        float[] v = new float[n * n * n];
        for (int z = 0, i = 0; z < n; z++) {
            for (int y = 0; y < n; y++) {
                for (int x = 0; x < n; x++, i++) {
                    double d = Math.sqrt((x - 11.5) * (x - 11.5) + (y - 11.5) * (y - 11.5) + (z - 11.5) * (z - 11.5));
                    v[i] = (float) Math.max(0, 300 - 20 * d) * scale;
                }
            }
        }
        return new Volume("ball", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    @Test
    void theTwoDTransferFunctionGivesTheSameImageInAnyUnits() {
        // Levoy's classification is the same for values times k with the widget's base times k (the radius is in
        // value per gradient): powers of two scale every step exactly, so the images must be the same to the bit,
        // also where the squares of the gradient would overflow or underflow a float (found by review)
        RenderSettings s = RenderSettings.builder().mode(RenderMode.TF2D).shading(true).build();
        int[] reference = null;
        for (float k : new float[] {1, 0x1p-80f, 0x1p66f}) {
            Volume v = ball(k);
            volvis.volume.GradientVolume g = volvis.volume.GradientVolume.of(v);
            volvis.tf.TransferFunction2D w = new volvis.tf.TransferFunction2D(java.util.List.of(new volvis.tf.TriangleWidget(150 * k, 0.5, 0.8, 1, 0.9, 0.7)));
            Scene scene = new Scene(v, g, TransferFunction.greyRamp(0, 300 * k), w);
            try (RaycastRenderer r = new RaycastRenderer(2)) {
                int[] img = r.render(scene, Camera.resetFor(v, 30, 20, 1), 48, 48, s).argb();
                if (reference == null) {
                    reference = img;
                    assertTrue(java.util.Arrays.stream(img).filter(p -> (p & 0xFFFFFF) != 0).count() > 100, "the ball's shell shows");
                } else {
                    assertArrayEquals(reference, img, "values times " + k);
                }
            }
        }
    }

    @Test
    void aConstantVolumeOfAnyMagnitudeShowsTheTopOfTheColourMap() {
        for (float c : new float[] {7, 1e8f, -3e9f, 0x1p24f}) {
            float[] w = ColourMap.window(RenderTestSupport.constant(4, c));
            assertTrue(w[0] < w[1], c + ": a window of some width " + java.util.Arrays.toString(w));
            assertEquals(1f, (c - w[0]) * (1f / (w[1] - w[0])), c + ": at the top of the map");
        }
    }

    @Test
    void theSmallestImageIsOnePixelAndNoneIsRefused() {
        Volume v = RenderTestSupport.constant(4, 100);
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 1), false);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            assertEquals(2, r.threads());
            Camera cam = Camera.resetFor(v, 0, 0, 1);
            RenderResult one = r.render(scene, cam, 1, 1, RenderSettings.builder().mode(RenderMode.MIP).build());
            assertEquals(1, one.argb().length);
            assertNotEquals(OPAQUE_BLACK, one.pixel(0, 0), "the centre ray sees the volume");
            assertThrows(IllegalArgumentException.class, () -> r.render(scene, cam, 0, 1, RenderSettings.builder().build()));
            assertThrows(IllegalArgumentException.class, () -> r.render(scene, cam, 1, 0, RenderSettings.builder().build()));
        }
    }

    @Test
    void aRenderOnAnInterruptedThreadIsCancelledAndTheInterruptIsKept() {
        Volume v = RenderTestSupport.constant(16, 100);
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 0.01), false);
        // one thread: the caller renders alone and must see its own interrupt; two: it shares the tiles with a worker
        for (int threads : new int[] {1, 2}) {
            try (RaycastRenderer r = new RaycastRenderer(threads)) {
                Camera cam = Camera.resetFor(v, 10, 10, 1);
                Thread.currentThread().interrupt();
                try {
                    assertThrows(CancellationException.class, () -> r.render(scene, cam, 256, 256, RenderSettings.builder().build()),
                            threads + " threads");
                    assertTrue(Thread.currentThread().isInterrupted(), "the caller's interrupt is restored");
                } finally {
                    Thread.interrupted();
                }
                // and the renderer still works afterwards
                assertEquals(64 * 64, r.render(scene, cam, 64, 64, RenderSettings.builder().build()).argb().length);
            }
        }
    }

    @Test
    void theInteractiveFillReproducesALinearImageUpToItsBordersAndHoldsTheLastTracedPixelsBeyond() {
        for (int[] size : new int[][] {{71, 64}, {10, 7}, {9, 9}}) {
            int w = size[0];
            int h = size[1];
            for (int k : new int[] {2, 3, 4}) {
                int lastX = (w - 1) / k * k;
                int lastY = (h - 1) / k * k;
                int[] image = new int[w * h];
                // the traced pixels (multiples of k) of a linear image; the rest is garbage to be replaced
                java.util.Arrays.fill(image, 0xFF123456);
                for (int y = 0; y < h; y += k) {
                    for (int x = 0; x < w; x += k) {
                        image[y * w + x] = linear(x, y);
                    }
                }
                Upsampler.fill(image, w, h, k);
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        // bilinear blending reproduces a linear image exactly; past the last traced row and
                        // column the last traced values are held
                        assertEquals(Integer.toHexString(linear(Math.min(x, lastX), Math.min(y, lastY))), Integer.toHexString(image[y * w + x]),
                                w + " x " + h + ", k = " + k + ", pixel " + x + ", " + y);
                    }
                }
            }
        }
    }

    @Test
    void theFillInBandsOfRowsIsTheFillOfTheWholeAndLeavesTracedPixelsAlone() {
        java.util.Random rnd = new java.util.Random(11);
        for (int[] size : new int[][] {{71, 64}, {33, 100}, {5, 3}}) {
            int w = size[0];
            int h = size[1];
            for (int k : new int[] {2, 3, 5, 8}) {
                int[] traced = new int[w * h];
                for (int i = 0; i < traced.length; i++) {
                    traced[i] = 0xFF000000 | rnd.nextInt(0x1000000);
                }
                int[] whole = traced.clone();
                Upsampler.fill(whole, w, h, k);
                int[] banded = traced.clone();
                // bands of uneven heights, filled last to first
                java.util.List<int[]> bands = new java.util.ArrayList<>();
                for (int y = 0; y < h; ) {
                    int next = Math.min(h, y + 1 + rnd.nextInt(7));
                    bands.add(new int[] {y, next});
                    y = next;
                }
                java.util.Collections.reverse(bands);
                for (int[] b : bands) {
                    Upsampler.fillRows(banded, w, h, k, b[0], b[1]);
                }
                assertArrayEquals(whole, banded, w + " x " + h + ", k = " + k);
                for (int y = 0; y < h; y += k) {
                    for (int x = 0; x < w; x += k) {
                        assertEquals(traced[y * w + x], whole[y * w + x], "traced pixel " + x + ", " + y);
                    }
                }
            }
        }
    }

    @Test
    void aCellOfFourEqualCornersTakesTheirColourAndAMixedOneTheirBilinearBlend() {
        java.util.Random rnd = new java.util.Random(23);
        // three colours on the traced grid, so that most cells have equal corners (as the background makes them); the
        // first without alpha, which the fill makes opaque
        int[] palette = {0x00000000, 0xFF10C080, 0xFFFFFFFF};
        int uniform = 0;
        int mixed = 0;
        int pixels = 0;
        for (int[] size : new int[][] {{71, 64}, {13, 29}, {4, 4}}) {
            int w = size[0];
            int h = size[1];
            for (int k : new int[] {2, 3, 5, 8}) {
                int lastX = (w - 1) / k * k;
                int lastY = (h - 1) / k * k;
                int[] image = new int[w * h];
                java.util.Arrays.fill(image, 0x00ABCDEF);
                for (int y = 0; y < h; y += k) {
                    for (int x = 0; x < w; x += k) {
                        image[y * w + x] = palette[rnd.nextInt(4) == 0 ? 1 + rnd.nextInt(2) : 0];
                    }
                }
                int[] traced = image.clone();
                Upsampler.fill(image, w, h, k);
                pixels += w * h;
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        int xa = Math.min(x / k * k, lastX);
                        int ya = Math.min(y / k * k, lastY);
                        int xb = Math.min(xa + k, lastX);
                        int yb = Math.min(ya + k, lastY);
                        int[] corners = {traced[ya * w + xa], traced[ya * w + xb], traced[yb * w + xa], traced[yb * w + xb]};
                        int p = image[y * w + x];
                        String where = w + " x " + h + ", k = " + k + ", pixel " + x + ", " + y;
                        if (x % k == 0 && y % k == 0) {
                            assertEquals(traced[y * w + x], p, where + " is traced: left alone");
                            continue;
                        }
                        assertEquals(0xFF, p >>> 24, where);
                        if (corners[0] == corners[1] && corners[0] == corners[2] && corners[0] == corners[3]) {
                            uniform++;
                            assertEquals(Integer.toHexString(0xFF000000 | corners[0]), Integer.toHexString(p), where);
                            continue;
                        }
                        mixed++;
                        // the bilinear blend in exact arithmetic, rounded: the fill may differ by its float rounding only
                        double fx = xb > xa ? (x - xa) / (double) (xb - xa) : 0;
                        double fy = yb > ya && y <= lastY ? (y - ya) / (double) (yb - ya) : 0;
                        for (int shift = 0; shift <= 16; shift += 8) {
                            int c00 = corners[0] >> shift & 0xFF;
                            int c10 = corners[1] >> shift & 0xFF;
                            int c01 = corners[2] >> shift & 0xFF;
                            int c11 = corners[3] >> shift & 0xFF;
                            double top = c00 + fx * (c10 - c00);
                            double bottom = c01 + fx * (c11 - c01);
                            double expected = top + fy * (bottom - top);
                            int c = p >> shift & 0xFF;
                            assertTrue(Math.abs(c - expected) <= 0.51, where + ": channel " + c + ", bilinear " + expected);
                        }
                    }
                }
            }
        }
        assertTrue(uniform > pixels / 4 && mixed > pixels / 4, "the test images have cells of equal corners and mixed ones: "
                + uniform + " and " + mixed + " of " + pixels);
    }

    private static int linear(int x, int y) {
        return 0xFF000000 | (2 * x) << 16 | (3 * y) << 8 | (x + y);
    }

    @Test
    void aFrameTakesTheTimeItSaysAndTheWorkersNeverKeepTheProgramAlive() {
        Volume v = RenderTestSupport.constant(16, 100);
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 0.01), false);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            long before = System.nanoTime();
            RenderResult res = r.render(scene, Camera.resetFor(v, 10, 10, 1), 128, 128, RenderSettings.builder().build());
            long wall = System.nanoTime() - before;
            assertTrue(res.nanos() > 0 && res.nanos() <= wall, "the frame's time " + res.nanos() + " ns lies within the call's " + wall);
            // a command-line run that ends without closing its renderer must still exit
            int workers = 0;
            for (Thread t : Thread.getAllStackTraces().keySet()) {
                if (t.getName().startsWith("volvis-render-")) {
                    workers++;
                    assertTrue(t.isDaemon(), t.getName() + " is a daemon thread");
                }
            }
            // two threads: the caller and one worker of the renderer's own
            assertTrue(workers >= 1, "the renderer's workers are found by name: " + workers);
        }
    }

    @Test
    void aResultSaysItsTimeInMilliseconds() {
        assertEquals(2.5, new RenderResult(new int[1], 1, 1, false, 2_500_000, 1).millis(), 1e-12);
    }

    @Test
    void zeroCoefficientsAreALegalLightAndANegativeOneIsNot() {
        Phong dark = new Phong(0, 0, 0, 0);
        assertEquals(0, dark.ambient());
        assertThrows(IllegalArgumentException.class, () -> new Phong(-1e-9, 0, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new Phong(0, -1e-9, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> new Phong(0, 0, -1e-9, 0));
        assertThrows(IllegalArgumentException.class, () -> new Phong(0, 0, 0, -1e-9));
        // finite as floats, which the ray loops light in: the largest float is legal, the next double past it not
        assertEquals(Float.MAX_VALUE, new Phong(Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE).shininess());
        double past = Math.nextUp((double) Float.MAX_VALUE);
        for (int i = 0; i < 4; i++) {
            double[] c = {0.1, 0.7, 0.2, 10};
            c[i] = past;
            assertThrows(IllegalArgumentException.class, () -> new Phong(c[0], c[1], c[2], c[3]), "coefficient " + i);
            c[i] = Double.POSITIVE_INFINITY;
            assertThrows(IllegalArgumentException.class, () -> new Phong(c[0], c[1], c[2], c[3]), "coefficient " + i);
        }
    }

    @Test
    void anOpacityUnitOfZeroIsRefused() {
        Volume v = RenderTestSupport.constant(2, 1);
        TransferFunction tf = RenderTestSupport.flat(1, 1, 1, 1);
        var t2 = new volvis.tf.TransferFunction2D(java.util.List.of());
        assertThrows(IllegalArgumentException.class, () -> new Scene(v, null, tf, t2, 0));
        assertEquals(1e-300, new Scene(v, null, tf, t2, 1e-300).opacityUnit());
    }

    @Test
    void everySliceAxisHasItsOwnName() {
        Set<String> names = new HashSet<>();
        for (Slice.Axis a : Slice.Axis.values()) {
            assertTrue(a.label().length() > 1, a + " has a name");
            names.add(a.label());
        }
        assertEquals(Slice.Axis.values().length, names.size());
    }

    @Test
    void theGlProjectionMapsTheNearAndFarPlanesToTheDepthRange() {
        Camera c = Camera.lookAt(new double[] {5, -3, 8}, new double[] {1, 2, -1}, new double[] {0.3, 1, 0.2}, 40, 1.5);
        double near = 2;
        double far = 50;
        double[] p = c.glProjection(near, far);
        double[] mv = c.glModelview();
        double[] eye = c.eye();
        double[] fwd = c.forward();
        double[] right = c.right();
        double[] up = c.up();
        for (double dist : new double[] {near, far, 7}) {
            // a point at this distance along the view, off the axis by known amounts
            double[] w = new double[3];
            for (int a = 0; a < 3; a++) {
                w[a] = eye[a] + dist * fwd[a] + 0.3 * dist * right[a] - 0.1 * dist * up[a];
            }
            double[] ndc = ndc(p, mv, w);
            double wantZ = dist == near ? -1 : (dist == far ? 1 : (far + near) / (far - near) - 2 * far * near / ((far - near) * dist));
            assertEquals(wantZ, ndc[2], 1e-12, "depth at " + dist);
            assertEquals(0.3 / Math.tan(Math.toRadians(20)) / 1.5, ndc[0], 1e-12, "x at " + dist);
            assertEquals(-0.1 / Math.tan(Math.toRadians(20)), ndc[1], 1e-12, "y at " + dist);
        }
    }

    private static double[] ndc(double[] p, double[] mv, double[] w) {
        double[] e = new double[4];
        for (int r = 0; r < 4; r++) {
            e[r] = mv[r] * w[0] + mv[4 + r] * w[1] + mv[8 + r] * w[2] + mv[12 + r];
        }
        double[] clip = new double[4];
        for (int r = 0; r < 4; r++) {
            clip[r] = p[r] * e[0] + p[4 + r] * e[1] + p[8 + r] * e[2] + p[12 + r] * e[3];
        }
        return new double[] {clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]};
    }

    @Test
    void aCameraFromArbitraryGlMatricesHasTheSameEyeAndRays() {
        Camera c = Camera.lookAt(new double[] {5, -3, 8}, new double[] {1, 2, -1}, new double[] {0.3, 1, 0.2}, 40, 1.5);
        Camera gl = Camera.fromGl(c.glModelview(), c.glProjection(1, 100));
        assertArrayEquals(c.eye(), gl.eye(), 1e-12);
        double[] a = new double[3];
        double[] b = new double[3];
        for (int y = 0; y < 30; y += 7) {
            for (int x = 0; x < 45; x += 11) {
                c.rayDirection(x, y, 45, 30, a);
                gl.rayDirection(x, y, 45, 30, b);
                assertArrayEquals(a, b, 1e-12);
            }
        }
    }

    @Test
    void aPointInTheEyesPlaneIsNotProjected() {
        Camera c = Camera.lookAt(new double[] {0, 0, 10}, new double[] {0, 0, 0}, new double[] {0, 1, 0}, 30, 1);
        assertNull(c.project(new double[] {3, 1, 10}, 100, 100), "beside the eye, in its plane");
        assertNull(c.project(new double[] {0, 0, 11}, 100, 100), "behind");
        assertArrayEquals(new double[] {50, 50}, c.project(new double[] {0, 0, 9.999}, 100, 100), 1e-9);
    }

    @Test
    void theCrossProductIsRightHanded() {
        assertArrayEquals(new double[] {2 * 6 - 3 * 5, 3 * 4 - 1 * 6, 1 * 5 - 2 * 4},
                Camera.cross(new double[] {1, 2, 3}, new double[] {4, 5, 6}), 0);
    }

    /**
     * Straight above or below, at any azimuth, the up and right vectors are the limits of those just short of
     * the pole: the view does not turn as the elevation reaches ±90 (the reference renderer's camera, right =
     * +y × back normalised, has the same limit).
     */
    @Test
    void straightDownTheUpVectorTurnsSmoothlyIntoTheView() {
        Volume v = RenderTestSupport.constant(4, 1);
        for (double az : new double[] {0, 30, 90, 135, 250, -60}) {
            for (double el : new double[] {90, -90}) {
                Camera at = Camera.resetFor(v, az, el, 1);
                Camera near = Camera.resetFor(v, az, el - Math.signum(el) * 1e-4, 1);
                assertArrayEquals(near.up(), at.up(), 1e-3, "up at azimuth " + az + ", elevation " + el);
                assertArrayEquals(near.right(), at.right(), 1e-3, "right at azimuth " + az + ", elevation " + el);
            }
        }
    }

    /** At every azimuth θ and elevation (the poles too) the right vector is level, (cos θ, 0, −sin θ), and up rises. */
    @Test
    void theRightVectorStaysLevelAtEveryElevation() {
        Volume v = RenderTestSupport.constant(4, 1);
        for (double az : new double[] {0, 30, 90, 135, 250, -60}) {
            double th = Math.toRadians(az);
            for (double el : new double[] {-90, -89.9, -45, -3, 0, 7, 60, 89.99, 90}) {
                Camera c = Camera.resetFor(v, az, el, 1);
                String at = "azimuth " + az + ", elevation " + el;
                assertArrayEquals(new double[] {Math.cos(th), 0, -Math.sin(th)}, c.right(), 1e-12, at);
                assertEquals(Math.cos(Math.toRadians(el)), c.up()[1], 1e-12, at + ": up's rise");
            }
        }
    }
}
