package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.BlockBounds;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * The rays' first and last hits ({@link FirstHits}): bounds that hold for every point of the ray in a block that is
 * not empty, from any eye (outside, close, inside the volume), close enough to pass over most of what lies before
 * and after, and the same pixels as marching every sample.
 */
class FirstHitsTest {
    private static final int W = 48;
    private static final int H = 40;

    /**
     * A few small blobs and single bright voxels in zero, a sheet one voxel thick on the grid's far x face, on an
     * odd grid with unequal spacing and an offset origin, so that the blocks at the far faces are partial.
     */
    private static Volume sparse() {
        int nx = 37;
        int ny = 30;
        int nz = 42;
        float[] v = new float[nx * ny * nz];
        Random rnd = new Random(5);
        for (int b = 0; b < 4; b++) {
            int cx = 3 + rnd.nextInt(nx - 6);
            int cy = 3 + rnd.nextInt(ny - 6);
            int cz = 3 + rnd.nextInt(nz - 6);
            double rad = 2 + rnd.nextInt(3);
            for (int k = 0; k < nz; k++) {
                for (int j = 0; j < ny; j++) {
                    for (int i = 0; i < nx; i++) {
                        double d = Math.sqrt((i - cx) * (i - cx) + (j - cy) * (j - cy) + (k - cz) * (k - cz));
                        if (d < rad) {
                            v[i + nx * (j + ny * k)] = (float) (220 * (1 - d / rad) + 30);
                        }
                    }
                }
            }
        }
        for (int n = 0; n < 5; n++) {
            v[rnd.nextInt(v.length)] = 255;
        }
        for (int k = 10; k < 25; k++) {
            for (int j = 5; j < 20; j++) {
                v[nx - 1 + nx * (j + ny * k)] = 180;
            }
        }
        return new Volume("sparse", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {0.9, 1.2, 0.7},
                new double[] {3, -5, 1}, v);
    }

    private static TransferFunction ramp() {
        return new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)),
                new ControlPoint(60, new TFColor(0.8, 0.4, 0.2, 0)),
                new ControlPoint(120, new TFColor(0.9, 0.7, 0.5, 0.3)),
                new ControlPoint(255, new TFColor(1, 1, 1, 0.8))));
    }

    /** Views of the volume: as render frames them, close enough that corners lie behind the eye, and from inside. */
    private static List<Camera> cameras(Volume v) {
        List<Camera> c = new ArrayList<>();
        double aspect = (double) W / H;
        for (double[] view : new double[][] {{0, 0}, {90, 0}, {37, 21}, {180, -45}, {123, 64}, {270, 89}}) {
            c.add(Camera.resetFor(v, view[0], view[1], aspect));
        }
        double[] centre = v.centre();
        double[] o = v.origin();
        double[] e = v.extent();
        // rolled about the view direction, so that the image's axes mix all three grid axes (the window's trackball does this)
        double d = 2.2 * Camera.boundingRadius(v);
        c.add(Camera.lookAt(new double[] {centre[0] + 0.6 * d, centre[1] + 0.5 * d, centre[2] + 0.62 * d}, centre,
                new double[] {0.5, 1, -0.3}, 30, aspect));
        c.add(Camera.lookAt(new double[] {centre[0] - 0.3 * d, centre[1] - 0.8 * d, centre[2] + 0.5 * d}, centre,
                new double[] {-0.7, 0.2, 1}, 30, aspect));
        // just outside the low corner, looking across the volume with a wide field of view
        c.add(Camera.lookAt(new double[] {o[0] - 0.5, o[1] - 0.3, o[2] - 0.4}, centre, new double[] {0, 1, 0}, 100, aspect));
        // inside, near a blob-free corner and near the centre, looking each way
        c.add(Camera.lookAt(new double[] {o[0] + 0.2 * e[0], o[1] + 0.8 * e[1], o[2] + 0.3 * e[2]}, centre, new double[] {0, 1, 0}, 70, aspect));
        c.add(Camera.lookAt(centre, new double[] {centre[0] + 1, centre[1] - 0.4, centre[2] + 0.2}, new double[] {0, 1, 0}, 90, aspect));
        c.add(Camera.lookAt(centre, new double[] {centre[0] - 0.3, centre[1], centre[2] - 1}, new double[] {0, 1, 0}, 90, aspect));
        return c;
    }

    private static Frame frame(Scene scene, Camera cam, RenderSettings s) {
        return new Frame(scene, cam, s, W, H, true, null);
    }

    /** The world distances along the ray through pixel (px, py) of the first and last points in a block that is not empty. */
    private static double[] hitsByMarching(Frame f, int px, int py) {
        Volume v = f.volume;
        BlockBounds bb = v.blockBounds();
        byte[] clearance = f.emptyBlocks.clearance;
        double[] eye = f.camera.eye();
        double[] dir = new double[3];
        f.camera.rayDirection(px, py, W, H, dir);
        double[] o = v.origin();
        double[] s = v.spacing();
        double dt = 0.04 * Math.min(s[0], Math.min(s[1], s[2]));
        double reach = 4 * Camera.boundingRadius(v) + Math.sqrt(
                Math.pow(eye[0] - v.centre()[0], 2) + Math.pow(eye[1] - v.centre()[1], 2) + Math.pow(eye[2] - v.centre()[2], 2));
        double first = Double.NaN;
        double last = Double.NaN;
        for (double t = 0; t < reach; t += dt) {
            double x = (eye[0] + t * dir[0] - o[0]) / s[0];
            double y = (eye[1] + t * dir[1] - o[1]) / s[1];
            double z = (eye[2] + t * dir[2] - o[2]) / s[2];
            if (x < 0 || y < 0 || z < 0 || x > v.nx() - 1 || y > v.ny() - 1 || z > v.nz() - 1) {
                continue;
            }
            int i = Math.min((int) x, v.nx() - 2) >> BlockBounds.SHIFT;
            int j = Math.min((int) y, v.ny() - 2) >> BlockBounds.SHIFT;
            int k = Math.min((int) z, v.nz() - 2) >> BlockBounds.SHIFT;
            if (clearance[i + bb.blocksX() * (j + bb.blocksY() * k)] < 0) {
                if (Double.isNaN(first)) {
                    first = t;
                }
                last = t;
            }
        }
        return new double[] {first, last};
    }

    @Test
    void everyPointOfARayInABlockThatIsNotEmptyLiesBetweenItsBounds() {
        RenderSettings s = RenderSettings.builder().step(0.4).build();
        int hit = 0;
        int missed = 0;
        int without = 0;
        // the solid volume's centre view has its eye inside a block that is not empty
        for (Volume v : new Volume[] {sparse(), solid()}) {
            Scene scene = RenderTestSupport.scene(v, ramp(), false);
            for (Camera cam : cameras(v)) {
                Frame f = frame(scene, cam, s);
                FirstHits hits = FirstHits.of(f, 1);
                if (hits == null) {
                    // only a frame whose eye is in or beside a block that is not empty does without the bounds
                    assertTrue(hitsByMarching(f, W / 2, H / 2)[0] < 1.5, "the eye is by such a block");
                    without++;
                    continue;
                }
                for (int py = 0; py < H; py++) {
                    for (int px = 0; px < W; px++) {
                        double[] marched = hitsByMarching(f, px, py);
                        if (Double.isNaN(marched[0])) {
                            missed++;
                            continue;
                        }
                        hit++;
                        String at = "pixel " + px + ", " + py + " from " + java.util.Arrays.toString(f.camera.eye());
                        assertFalse(hits.missesAll(hits.cell(px, py)), at);
                        assertTrue(hits.nearest(hits.cell(px, py)) <= marched[0], at + ": first hit " + marched[0] + " before " + hits.nearest(hits.cell(px, py)));
                        assertTrue(hits.farthest(hits.cell(px, py)) >= marched[1], at + ": last hit " + marched[1] + " after " + hits.farthest(hits.cell(px, py)));
                    }
                }
            }
        }
        assertTrue(hit > 2000 && missed > 2000, "rays that hit (" + hit + ") and rays that miss (" + missed + ")");
        // the solid volume's two eyes at its centre, its inside-corner eye and its outside-corner one, all by its blocks
        assertTrue(without >= 1 && without <= 4, without + " frames without the bounds");
    }

    /**
     * The corners are projected through the inverse of the camera's basis: a point on the ray of image position (u, v),
     * along u·right + v·up + forward, projects back to (u, v) even for a basis that is not quite orthonormal (Grid
     * accepts directions orthonormal to 1e-4, and an oblique grid's camera carries that skew).
     */
    @Test
    void aPointOnARayProjectsBackToItsImagePositionThroughASkewedBasis() {
        double[] right = {1, 2e-4, -1e-4};
        double[] up = {-1.5e-4, 1, 3e-4};
        double[] forward = {2e-4, -1e-4, 1};
        double[][] dual = FirstHits.dualRows(right, up, forward);
        assertNotNull(dual);
        for (double[] uvt : new double[][] {{0.3, -0.2, 5}, {-1.7, 0.9, 40}, {0, 0, 1}, {2.5, 2.5, 0.01}}) {
            double[] p = new double[3];
            for (int i = 0; i < 3; i++) {
                p[i] = uvt[2] * (uvt[0] * right[i] + uvt[1] * up[i] + forward[i]);
            }
            double a = Camera.dot(dual[0], p);
            double b = Camera.dot(dual[1], p);
            double t = Camera.dot(dual[2], p);
            assertEquals(uvt[2], t, 1e-12 * uvt[2]);
            assertEquals(uvt[0], a / t, 1e-12);
            assertEquals(uvt[1], b / t, 1e-12);
        }
        // a singular basis has no inverse, and the frame does without the bounds
        assertNull(FirstHits.dualRows(right, right, forward));
    }

    /** A frame whose eye is inside a block that is not empty, or within a voxel of one, does without the bounds; one two voxels off keeps them. */
    @Test
    void aFrameWhoseEyeIsByABlockThatIsNotEmptyDoesWithoutTheBounds() {
        int n = 17;
        float[] values = new float[n * n * n];
        values[10 + n * (6 + n * 14)] = 255;
        Volume v = new Volume("one", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
        Scene scene = RenderTestSupport.scene(v, ramp(), false);
        RenderSettings s = RenderSettings.builder().build();
        // the block (2, 1, 3) is the box [8, 12] x [4, 8] x [12, 16]; the eyes look away from it, along -z
        for (double[] eye : new double[][] {{10, 6, 14}, {12.5, 6, 14}, {10, 8.9, 14}}) {
            Camera cam = Camera.lookAt(eye, new double[] {eye[0], eye[1], eye[2] - 1}, new double[] {0, 1, 0}, 60, 1);
            assertNull(FirstHits.of(frame(scene, cam, s), 1), java.util.Arrays.toString(eye));
        }
        for (double[] eye : new double[][] {{14.5, 6, 14}, {10, 10.5, 14}, {10, 6, 9.5}}) {
            Camera cam = Camera.lookAt(eye, new double[] {eye[0], eye[1], eye[2] - 1}, new double[] {0, 1, 0}, 60, 1);
            assertNotNull(FirstHits.of(frame(scene, cam, s), 1), java.util.Arrays.toString(eye));
        }
        // at 1024 x 1024 a pixel spans the samples' sideways rounding (3.1e-4 voxels) at about half a voxel from the eye,
        // so an eye 1.5 voxels from the block does without the bounds there, and keeps them at 48 x 40 and 256 x 256
        double[] eye = {13.5, 6, 14};
        Camera cam = Camera.lookAt(eye, new double[] {eye[0], eye[1], eye[2] - 1}, new double[] {0, 1, 0}, 60, 1);
        assertNotNull(FirstHits.of(frame(scene, cam, s), 1));
        assertNotNull(FirstHits.of(new Frame(scene, cam, s, 256, 256, true, null), 1));
        assertNull(FirstHits.of(new Frame(scene, cam, s, 1024, 1024, true, null), 1));
        assertNull(FirstHits.of(new Frame(scene, cam, s, 1024, 300, true, null), 1), "the narrower of the pixel's two sides");
        assertNull(FirstHits.of(new Frame(scene, cam, s, 300, 1024, true, null), 1), "the narrower of the pixel's two sides");
        // the same at a spacing of 2: the sideways error and the rule's distance scale with it (1.9 voxels at 1024², a
        // voxel at 256²), so an eye 1.5 voxels (3 world units) from the block does without them at 1024² only
        Volume wide = new Volume("one", DataType.FLOAT, new int[] {n, n, n}, new double[] {2, 2, 2}, new double[] {0, 0, 0}, values);
        Scene wideScene = RenderTestSupport.scene(wide, ramp(), false);
        double[] far = {27, 12, 28};
        Camera wideCam = Camera.lookAt(far, new double[] {far[0], far[1], far[2] - 1}, new double[] {0, 1, 0}, 60, 1);
        assertNotNull(FirstHits.of(new Frame(wideScene, wideCam, s, 256, 256, true, null), 1));
        assertNull(FirstHits.of(new Frame(wideScene, wideCam, s, 1024, 1024, true, null), 1));
    }

    /**
     * The bounds are close: most rays that meet nothing are known to, and nine in ten rays' bounds lie within two
     * blocks of their first and last hits (a bounding rectangle is wider than a block's outline, so a few rays near
     * a block's image but not through it take its distance). This is what makes them worth their cost; a bound of 0,
     * or of the whole image for every block, would be exact and useless.
     */
    @Test
    void theBoundsAreCloseToTheHitsTheyBound() {
        Volume v = sparse();
        Scene scene = RenderTestSupport.scene(v, ramp(), false);
        RenderSettings s = RenderSettings.builder().step(0.4).build();
        double block = (1 << BlockBounds.SHIFT) * 1.2 * Math.sqrt(3);
        for (Camera cam : cameras(v).subList(0, 8)) {
            Frame f = frame(scene, cam, s);
            FirstHits hits = FirstHits.of(f, 1);
            int known = 0;
            int missed = 0;
            List<Double> before = new ArrayList<>();
            List<Double> after = new ArrayList<>();
            for (int py = 0; py < H; py++) {
                for (int px = 0; px < W; px++) {
                    double[] marched = hitsByMarching(f, px, py);
                    if (Double.isNaN(marched[0])) {
                        missed++;
                        known += hits.missesAll(hits.cell(px, py)) ? 1 : 0;
                        continue;
                    }
                    before.add(marched[0] - hits.nearest(hits.cell(px, py)));
                    after.add(hits.farthest(hits.cell(px, py)) - marched[1]);
                }
            }
            String at = "from " + java.util.Arrays.toString(f.camera.eye());
            assertTrue(known > 0.6 * missed, known + " of " + missed + " rays that meet nothing known to " + at);
            before.sort(null);
            after.sort(null);
            assertTrue(before.get(before.size() * 9 / 10) < 2 * block, "first hits' 90th percentile " + before.get(before.size() * 9 / 10) + " " + at);
            assertTrue(after.get(after.size() * 9 / 10) < 2 * block, "last hits' 90th percentile " + after.get(after.size() * 9 / 10) + " " + at);
        }
    }

    /**
     * The samples a ray function is told to look at hold every sample in a block that is not empty, for rays set
     * up as the renderer sets them up (samples at tStart + s·step, positions rounded to float), with a jump.
     */
    @Test
    void theSamplesLookedAtHoldEverySampleInABlockThatIsNotEmpty() {
        Volume v = sparse();
        Scene scene = RenderTestSupport.scene(v, ramp(), false);
        BlockBounds bb = v.blockBounds();
        int jump = 3;
        double[] o = v.origin();
        double[] sp = v.spacing();
        int passedOver = 0;
        int looked = 0;
        // a step under a world unit and one over it (a distance divided by the step either way)
        for (double step : new double[] {0.4, 2.5}) {
            RenderSettings s = RenderSettings.builder().step(step).interactive(true).jump(jump).interactiveStepFactor(1).build();
            for (Camera cam : cameras(v)) {
                // three times the size, so that a frame traced at every third pixel still casts its bounds
                Frame f = new Frame(scene, cam, s, 3 * W, 3 * H, true, null);
                FirstHits hits = FirstHits.of(f, jump);
                byte[] clearance = f.emptyBlocks.clearance;
                double[] eye = f.camera.eye();
                double[] dir = new double[3];
                for (int py = 0; py < 3 * H; py += jump) {
                    for (int px = 0; px < 3 * W; px += jump) {
                        f.camera.rayDirection(px, py, 3 * W, 3 * H, dir);
                        double[] t = RenderTestSupport.clip(v, eye, dir, RaycastRenderer.INSET);
                        if (!(t[1] >= t[0])) {
                            continue;
                        }
                        int samples = (int) Math.floor((t[1] - t[0]) / f.step) + 1;
                        int count = hits.sampleCount(hits.cell(px, py), t[0], f.step, samples);
                        int first = hits.firstSample(hits.cell(px, py), t[0], f.step, count);
                        assertTrue(0 <= first && first <= count && count <= samples, first + ", " + count + ", " + samples);
                        double ex = (eye[0] - o[0]) / sp[0];
                        double ey = (eye[1] - o[1]) / sp[1];
                        double ez = (eye[2] - o[2]) / sp[2];
                        double vx = dir[0] / sp[0];
                        double vy = dir[1] / sp[1];
                        double vz = dir[2] / sp[2];
                        float x0 = (float) (ex + t[0] * vx);
                        float y0 = (float) (ey + t[0] * vy);
                        float z0 = (float) (ez + t[0] * vz);
                        float dx = (float) (f.step * vx);
                        float dy = (float) (f.step * vy);
                        float dz = (float) (f.step * vz);
                        for (int k = 0; k < samples; k++) {
                            if (k >= first && k < count) {
                                looked++;
                                continue;
                            }
                            passedOver++;
                            float x = x0 + k * dx;
                            float y = y0 + k * dy;
                            float z = z0 + k * dz;
                            int i = Math.min((int) x, v.nx() - 2) >> BlockBounds.SHIFT;
                            int j = Math.min((int) y, v.ny() - 2) >> BlockBounds.SHIFT;
                            int kk = Math.min((int) z, v.nz() - 2) >> BlockBounds.SHIFT;
                            assertTrue(clearance[i + bb.blocksX() * (j + bb.blocksY() * kk)] > 0,
                                    "sample " + k + " of pixel " + px + ", " + py + " (looked at " + first + " to " + count + ")");
                        }
                    }
                }
            }
        }
        assertTrue(passedOver > looked / 2, passedOver + " samples passed over, " + looked + " looked at");
    }

    /**
     * An eye in (or within a hundredth of a voxel of) a block that is not empty is known to be, on each side of the
     * block and at the volume's far face; an eye beyond that, in an empty block or outside the volume, is not.
     */
    @Test
    void anEyeIsInABlockThatIsNotEmptyWithinAHundredthOfAVoxel() {
        int n = 17;
        float[] values = new float[n * n * n];
        // one bright voxel inside block (2, 1, 3): every cell that holds it is in that block, the box [8, 12] x [4, 8] x [12, 16]
        values[10 + n * (6 + n * 14)] = 255;
        // and one in each of the blocks at the grid's two far corners, (0, 0, 0) and (3, 3, 3)
        values[1 + n * (1 + n * 1)] = 255;
        values[15 + n * (15 + n * 15)] = 255;
        // and in block (0, 1, 1), which a block index past the far x face (4, 0, 1) would alias in the flat array
        values[1 + n * (5 + n * 5)] = 255;
        Volume v = new Volume("one", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
        Frame f = frame(RenderTestSupport.scene(v, ramp(), false), Camera.resetFor(v, 0, 0, 1), RenderSettings.builder().build());
        byte[] c = f.emptyBlocks.clearance;
        BlockBounds bb = v.blockBounds();
        assertTrue(c[2 + bb.blocksX() * (1 + bb.blocksY() * 3)] < 0, "the block is not empty");
        double[][] in = {{10, 6, 14}, {12.005, 6, 14}, {7.995, 6, 14}, {10, 3.995, 14}, {10, 8.005, 14}, {10, 6, 11.995},
            {10, 6, 16.005}, {12, 8, 16}, {8, 4, 12}};
        double[][] out = {{12.02, 6, 14}, {7.98, 6, 14}, {10, 3.98, 14}, {10, 8.02, 14}, {10, 6, 11.98}, {10, 6, 16.02},
            {6, 6, 6}, {14, 14, 2}, {-5, 6, 14}, {10, -0.5, 14}, {10, 6, 30}};
        for (double[] e : in) {
            assertTrue(FirstHits.eyeInBlockNotEmpty(c, bb, e[0], e[1], e[2], n - 1, n - 1, n - 1, 0.01), java.util.Arrays.toString(e));
        }
        for (double[] e : out) {
            assertFalse(FirstHits.eyeInBlockNotEmpty(c, bb, e[0], e[1], e[2], n - 1, n - 1, n - 1, 0.01), java.util.Arrays.toString(e));
        }
        // at the volume's faces, where the corner blocks are: within a hundredth of a voxel (exactly at it too) and not beyond
        double near = 0.01;
        double far = n - 1 + near;
        double[][] atFaces = {{-near, 2, 2}, {2, -near, 2}, {2, 2, -near}, {-0.005, 1, 1}, {1, -0.005, 1}, {1, 1, -0.005},
            {far, 14, 14}, {14, far, 14}, {14, 14, far}, {16.005, 15, 15}, {15, 16.005, 15}, {15, 15, 16.005}};
        for (double[] e : atFaces) {
            assertTrue(FirstHits.eyeInBlockNotEmpty(c, bb, e[0], e[1], e[2], n - 1, n - 1, n - 1, 0.01), java.util.Arrays.toString(e));
        }
        // at the far x face, where 16 + 0.01 rounds to block 4, one past the grid: the empty block (3, 0, 1), not its alias
        assertFalse(FirstHits.eyeInBlockNotEmpty(c, bb, 16.005, 2, 6, n - 1, n - 1, n - 1, 0.01));
        double[][] beyondFaces = {{-0.02, 2, 2}, {2, -0.02, 2}, {2, 2, -0.02}, {16.02, 14, 14}, {14, 16.02, 14}, {14, 14, 16.02}};
        for (double[] e : beyondFaces) {
            assertFalse(FirstHits.eyeInBlockNotEmpty(c, bb, e[0], e[1], e[2], n - 1, n - 1, n - 1, 0.01), java.util.Arrays.toString(e));
        }
    }

    /** From an eye inside the volume but in no block that is not empty, the rays' first bounds are not all 0. */
    @Test
    void anEyeInsideTheVolumeButOutsideEveryBlockNotEmptyKeepsItsFirstBounds() {
        Volume v = sparse();
        Scene scene = RenderTestSupport.scene(v, ramp(), false);
        Camera inside = cameras(v).get(9);
        Frame f = frame(scene, inside, RenderSettings.builder().build());
        double[] e = f.camera.eye();
        double[] o = v.origin();
        double[] s = v.spacing();
        double ex = (e[0] - o[0]) / s[0];
        double ey = (e[1] - o[1]) / s[1];
        double ez = (e[2] - o[2]) / s[2];
        assertTrue(ex > 0 && ey > 0 && ez > 0 && ex < v.nx() - 1 && ey < v.ny() - 1 && ez < v.nz() - 1, "inside the volume");
        FirstHits hits = FirstHits.of(f, 1);
        int far = 0;
        for (int py = 0; py < H; py++) {
            for (int px = 0; px < W; px++) {
                far += hits.nearest(hits.cell(px, py)) > 4 * s[1] ? 1 : 0;
            }
        }
        assertTrue(far > W * H / 2, far + " of " + W * H + " rays' first bounds more than a block away");
    }

    @Test
    void theBoundaryBlocksAreTheBlocksThatAreNotEmptyWithAFaceNeighbourEmptyOrBeyondTheGrid() {
        Volume v = sparse();
        Scene scene = RenderTestSupport.scene(v, ramp(), false);
        Frame f = frame(scene, Camera.resetFor(v, 0, 0, 1), RenderSettings.builder().build());
        BlockBounds bb = v.blockBounds();
        int nx = bb.blocksX();
        int ny = bb.blocksY();
        int nz = bb.blocksZ();
        byte[] c = f.emptyBlocks.clearance;
        List<Integer> expected = new ArrayList<>();
        int inner = 0;
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    int b = i + nx * (j + ny * k);
                    if (c[b] > 0) {
                        continue;
                    }
                    boolean open = false;
                    int[][] faces = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
                    for (int[] d : faces) {
                        int a = i + d[0];
                        int e = j + d[1];
                        int g = k + d[2];
                        open |= a < 0 || e < 0 || g < 0 || a >= nx || e >= ny || g >= nz || c[a + nx * (e + ny * g)] > 0;
                    }
                    if (open) {
                        expected.add(b);
                    } else {
                        inner++;
                    }
                }
            }
        }
        assertTrue(inner > 0 && expected.size() > 10, "blocks inside (" + inner + ") and on the boundary (" + expected.size() + ")");
        assertArrayEquals(expected.stream().mapToInt(Integer::intValue).toArray(), f.emptyBlocks.boundaryBlocks());
    }

    /** A block of solid values fills the grid's middle and two thin slabs touch its faces, so blocks inside are not on the boundary. */
    private static Volume solid() {
        return solid(6, 27);
    }

    /** As {@link #solid()}, the solid block over [lo, hi) on each axis. */
    private static Volume solid(int lo, int hi) {
        int n = 33;
        float[] v = new float[n * n * n];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    boolean core = i >= lo && i < hi && j >= lo && j < hi && k >= lo && k < hi;
                    boolean slab = i <= 1 || k >= 31;
                    v[i + n * (j + n * k)] = core ? 200 : slab && (j % 9 < 4) ? 150 : 0;
                }
            }
        }
        return new Volume("solid", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    private static void assertSameImages(Scene scene, RenderSettings s, List<Camera> cams) {
        assertSameImages(scene, s, cams, W, H);
    }

    /** At w x h: a frame traced at every third pixel needs a larger image to cast its bounds (see PIXELS_PER_BLOCK). */
    private static void assertSameImages(Scene scene, RenderSettings s, List<Camera> cams, int w, int h) {
        try (RaycastRenderer skip = new RaycastRenderer(2); RaycastRenderer plain = new RaycastRenderer(2)) {
            plain.setSkipping(false);
            int showing = 0;
            for (Camera cam : cams) {
                int[] a = skip.render(scene, cam, w, h, s).argb();
                int[] b = plain.render(scene, cam, w, h, s).argb();
                assertArrayEquals(b, a, s.mode().label() + " from " + java.util.Arrays.toString(cam.eye()));
                int lit = 0;
                for (int p : b) {
                    lit += (p & 0xffffff) != 0 ? 1 : 0;
                }
                showing += lit > 0 ? 1 : 0;
            }
            assertTrue(showing >= cams.size() - 2, "something shows in " + showing + " of " + cams.size() + " views");
        }
    }

    /** From every eye, with jitter, crops, a clipping plane and resolution jumps: the images marching every sample gives. */
    @Test
    void compositingAndThe2DFunctionGiveTheImagesOfMarchingEverySample() {
        for (Volume v : new Volume[] {sparse(), solid()}) {
            Scene base = RenderTestSupport.scene(v, ramp(), true);
            Scene scene = new Scene(v, base.gradient(), base.transferFunction(), new TransferFunction2D(List.of(
                    new TriangleWidget(150, 0.5, 0.8, 1, 0.6, 0.4), new TriangleWidget(220, 2, 0.2, 0.3, 0.5, 1))));
            List<Camera> cams = cameras(v);
            for (RenderMode mode : new RenderMode[] {RenderMode.COMPOSITE, RenderMode.TF2D}) {
                assertSameImages(scene, RenderSettings.builder().mode(mode).shading(true).step(0.37).build(), cams);
                assertSameImages(scene, RenderSettings.builder().mode(mode).jitter(1).step(0.5).build(), cams);
                assertSameImages(scene, RenderSettings.builder().mode(mode).interactive(true).jump(3).build(), cams, 3 * W, 3 * H);
                assertSameImages(scene, RenderSettings.builder().mode(mode).shading(true)
                        .crop(new CropBox(0.1, 0.9, 0.2, 1, 0, 0.7)).clip(new ClipPlane(true, 0.6, 0, 0.8, 2)).build(), cams);
            }
        }
    }

    /**
     * On an oblique grid (turned 30 degrees about z and tilted 20 about x, as NIfTI and NRRD files with direction
     * matrices give), the rays march in the grid's own frame; the bounds are cast in it too, and compositing, the 2D
     * function and MIP draw what marching every sample draws.
     */
    @Test
    void anObliqueGridGivesTheImagesOfMarchingEverySample() {
        Volume axis = raised();
        Volume v = new Volume("oblique", DataType.FLOAT, new volvis.volume.Grid(new int[] {axis.nx(), axis.ny(), axis.nz()},
                axis.spacing(), axis.origin(), RenderTestSupport.obliqueDirection()), axis.values().clone());
        Scene base = RenderTestSupport.scene(v, ramp(), true);
        Scene scene = new Scene(v, base.gradient(), base.transferFunction(), new TransferFunction2D(List.of(
                new TriangleWidget(150, 0.5, 0.8, 1, 0.6, 0.4))));
        List<Camera> cams = cameras(v);
        for (RenderMode mode : new RenderMode[] {RenderMode.COMPOSITE, RenderMode.TF2D, RenderMode.MIP}) {
            RenderSettings s = RenderSettings.builder().mode(mode).shading(true).colourMap(ColourMap.VIRIDIS).build();
            assertTrue(FirstHits.applies(frame(scene, cams.get(0), s)), mode.label());
            assertSameImages(scene, s, cams);
        }
    }

    /** A frame with more boundary blocks than a quarter of its traced pixels does without the bounds (they would cost more than they spare). */
    @Test
    void aFrameOfFewRaysForItsBoundaryBlocksDoesWithoutTheBounds() {
        Volume v = sparse();
        Scene scene = RenderTestSupport.scene(v, ramp(), false);
        Camera cam = Camera.resetFor(v, 30, 20, 1);
        Frame big = new Frame(scene, cam, RenderSettings.builder().build(), W, H, true, null);
        int boundary = big.emptyBlocks.boundaryBlocks().length;
        assertTrue(boundary * FirstHits.PIXELS_PER_BLOCK <= W * H, boundary + " boundary blocks");
        assertNotNull(FirstHits.of(big, 1));
        // the same frame traced at every third pixel, and a frame just too small for them
        int side = (int) Math.ceil(Math.sqrt(boundary * FirstHits.PIXELS_PER_BLOCK)) - 1;
        Frame small = new Frame(scene, cam, RenderSettings.builder().build(), side, side, true, null);
        assertNull(FirstHits.of(small, 1), side + " x " + side + " for " + boundary + " blocks");
        Frame enough = new Frame(scene, cam, RenderSettings.builder().build(), side + 2, side + 2, true, null);
        assertNotNull(FirstHits.of(enough, 1), (side + 2) + " x " + (side + 2) + " for " + boundary + " blocks");
        int jump = 3;
        boolean fits = boundary * FirstHits.PIXELS_PER_BLOCK <= ((W + jump - 1) / jump) * ((H + jump - 1) / jump);
        assertEquals(fits, FirstHits.of(new Frame(scene, cam, RenderSettings.builder().interactive(true).jump(jump).build(),
                W, H, true, null), jump) != null);
        // and it draws the same without them
        try (RaycastRenderer skip = new RaycastRenderer(2); RaycastRenderer plain = new RaycastRenderer(2)) {
            plain.setSkipping(false);
            RenderSettings s = RenderSettings.builder().build();
            assertArrayEquals(plain.render(scene, cam, side, side, s).argb(), skip.render(scene, cam, side, side, s).argb());
        }
    }

    /** The sparse volume raised by 37, so that its minimum's colour in viridis is not black. */
    private static Volume raised() {
        Volume v = sparse();
        float[] values = v.values().clone();
        for (int p = 0; p < values.length; p++) {
            values[p] += 37;
        }
        return new Volume("raised", DataType.FLOAT, new int[] {v.nx(), v.ny(), v.nz()}, v.spacing(), v.origin(), values);
    }

    /**
     * MIP passes over the samples in blocks at the volume's minimum: the same images as marching every sample, a ray
     * that meets only such blocks in the minimum's colour (not black, in viridis), from every eye, with jitter, crops, a
     * clip, nearest samples and resolution jumps.
     */
    @Test
    void mipGivesTheImagesOfMarchingEverySample() {
        // the smaller solid holds the centre view's eye, with most blocks at the minimum
        for (Volume v : new Volume[] {raised(), solid(11, 22)}) {
            Scene scene = RenderTestSupport.scene(v, ramp(), false);
            List<Camera> cams = cameras(v);
            RenderSettings.Builder mip = RenderSettings.builder().mode(RenderMode.MIP).colourMap(ColourMap.VIRIDIS);
            assertTrue(FirstHits.applies(frame(scene, cams.get(0), mip.build())), "MIP's bounds are used on " + v.name());
            assertSameImages(scene, mip.step(0.37).build(), cams);
            assertSameImages(scene, mip.jitter(1).step(0.5).build(), cams);
            assertSameImages(scene, mip.jitter(0).interpolation(Interpolation.NEAREST).build(), cams);
            assertSameImages(scene, mip.interpolation(Interpolation.TRILINEAR).interactive(true).jump(3).build(), cams, 3 * W, 3 * H);
            assertSameImages(scene, mip.interactive(false)
                    .crop(new CropBox(0.1, 0.9, 0.2, 1, 0, 0.7)).clip(new ClipPlane(true, 0.6, 0, 0.8, 2)).build(), cams);
        }
    }

    /**
     * MIP's blocks that may change a pixel are those whose upper bound is above the volume's minimum, their boundary
     * the same rule as compositing's; the bounds are used only where at least half the blocks are at the minimum.
     */
    @Test
    void mipsBlocksAreThoseAboveTheMinimum() {
        Volume v = raised();
        BlockBounds bb = v.blockBounds();
        FirstHits.Blocks blocks = FirstHits.mipBlocks(v);
        int atFloor = 0;
        for (int b = 0; b < bb.blockCount(); b++) {
            boolean above = bb.upper()[b] > v.min();
            assertEquals(above, blocks.marks()[b] < 0, "block " + b);
            atFloor += above ? 0 : 1;
        }
        assertEquals(atFloor / (double) bb.blockCount(), blocks.floorShare(), 1e-12);
        assertTrue(blocks.floorShare() > FirstHits.MIP_FLOOR_SHARE, "mostly blocks at the minimum: " + blocks.floorShare());
        assertArrayEquals(EmptyBlocks.boundaryOf(blocks.marks(), bb), blocks.boundary());
        assertTrue(blocks.boundary().length > 0);
        // noise over the whole grid leaves no block at the minimum: MIP's bounds would cost more than they spare
        Random rnd = new Random(3);
        float[] noise = new float[20 * 20 * 20];
        for (int p = 0; p < noise.length; p++) {
            noise[p] = rnd.nextFloat();
        }
        Volume noisy = new Volume("noise", DataType.FLOAT, new int[] {20, 20, 20}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, noise);
        Frame f = frame(RenderTestSupport.scene(noisy, ramp(), false), Camera.resetFor(noisy, 30, 20, 1),
                RenderSettings.builder().mode(RenderMode.MIP).build());
        assertTrue(FirstHits.mipBlocks(noisy).floorShare() < 0.01);
        assertFalse(FirstHits.applies(f));
    }

    @Test
    void onlyCompositingThe2DFunctionAndMipOnVolumesItsBoundsHoldForPassOverSamples() {
        Volume v = sparse();
        Scene scene = RenderTestSupport.scene(v, ramp(), true);
        Camera cam = Camera.resetFor(v, 30, 20, 1);
        for (RenderMode mode : RenderMode.values()) {
            Frame f = frame(scene, cam, RenderSettings.builder().mode(mode).build());
            boolean expected = mode == RenderMode.COMPOSITE || mode == RenderMode.TF2D || mode == RenderMode.MIP;
            assertEquals(expected, FirstHits.applies(f), mode.label());
            assertEquals(expected, FirstHits.of(f, 1) != null, mode.label());
            assertEquals(mode != RenderMode.MIP, !expected || FirstHits.of(f, 1).blackWhenMissed(), mode.label());
        }
        // MIP with a cubic filter, whose samples in blocks at the minimum may dip below it, and without skipping
        assertFalse(FirstHits.applies(frame(scene, cam, RenderSettings.builder().mode(RenderMode.MIP)
                .interpolation(Interpolation.CUBIC_BSPLINE).build())));
        assertNull(FirstHits.of(new Frame(scene, cam, RenderSettings.builder().mode(RenderMode.MIP).build(), W, H, false, null), 1));
        // without skipping there are no empty blocks to pass over
        assertNull(FirstHits.of(new Frame(scene, cam, RenderSettings.builder().build(), W, H, false, null), 1));
        // a flat axis, which the rays do not follow, and an axis longer than the rounding bound allows
        for (int[] dims : new int[][] {{8, 1, 8}, {FirstHits.MAX_AXIS + 1, 2, 2}, {FirstHits.MAX_AXIS, 2, 2}}) {
            float[] values = new float[dims[0] * dims[1] * dims[2]];
            values[values.length / 2] = 255;
            Volume w = new Volume("w", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
            Frame f = frame(RenderTestSupport.scene(w, ramp(), false), Camera.resetFor(w, 30, 20, 1), RenderSettings.builder().build());
            assertEquals(dims[1] > 1 && dims[0] <= FirstHits.MAX_AXIS, FirstHits.applies(f), java.util.Arrays.toString(dims));
        }
    }
}
