package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * MinIP and the average against closed forms. Along a ray the trilinear reconstruction of one voxel is
 * the product of three hat functions h(u) = max(0, 1 − |u|), one per axis, so a slab of value c on
 * slices ka..kb has the profile c on [ka, kb] falling linearly to 0 one voxel beyond each side (its
 * integral across the slab is c (kb − ka + 1) voxels), and a single voxel of value V at p has
 * V h(x − px) h(y − py) h(z − pz). A ray through the front and back faces of the box (clipped by
 * {@link RaycastRenderer#INSET}) has path length L = (nz − 1 − 2 inset) / |d_z| in voxels of z, and the
 * integral across the slab is c (kb − ka + 1) / |d_z|, so its mean is c (kb − ka + 1) / (nz − 1 − 2 inset)
 * whatever its direction. The grey map is over [min, max] of the volume.
 */
class MinimumAndAverageTest {
    private static final int NX = 41;
    private static final int NY = 41;
    private static final int NZ = 21;
    /** An odd image size: the centre pixel's ray is the camera's axis, through the box's centre column. */
    private static final int SIZE = 61;

    /** Values to fill before the volume is made of them ({@link #volume}): a volume derives its range once. */
    private static float[] values(float background) {
        float[] v = new float[NX * NY * NZ];
        java.util.Arrays.fill(v, background);
        return v;
    }

    private static Volume volume(float[] v) {
        return new Volume("test", DataType.FLOAT, new int[] {NX, NY, NZ}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    private static void set(float[] v, int i, int j, int k, float value) {
        v[i + NX * (j + NY * k)] = value;
    }

    private static RenderResult render(Volume v, RenderMode m, Interpolation in, double step) {
        return render(v, m, in, step, SIZE);
    }

    private static RenderResult render(Volume v, RenderMode m, Interpolation in, double step, int size) {
        Scene scene = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 255), false);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            return r.render(scene, Camera.resetFor(v, 0, 0, 1), size, size,
                    RenderSettings.builder().mode(m).interpolation(in).step(step).build());
        }
    }

    /** The grey level of pixel (x, y). */
    private static int grey(RenderResult r, int x, int y) {
        return Pixels.green(r.pixel(x, y));
    }

    private static double hat(double u) {
        return Math.max(0, 1 - Math.abs(u));
    }

    /** The ray of pixel (x, y) of a size x size image: the eye and the unit direction, in world (= voxel) coordinates. */
    private static double[] rayOf(Volume v, int x, int y, int size) {
        Camera cam = Camera.resetFor(v, 0, 0, 1);
        double[] d = new double[3];
        cam.rayDirection(x, y, size, size, d);
        double[] e = cam.eye();
        return new double[] {e[0], e[1], e[2], d[0], d[1], d[2]};
    }

    @Test
    void theAverageOfASlabIsItsIntegralOverThePathLengthAtEveryPixelThroughTheFaces() {
        float[] slab = values(0);
        int ka = 8;
        int kb = 12;
        float c = 200;
        for (int k = ka; k <= kb; k++) {
            for (int j = 0; j < NY; j++) {
                for (int i = 0; i < NX; i++) {
                    set(slab, i, j, k, c);
                }
            }
        }
        Volume v = volume(slab);
        double mean = c * (kb - ka + 1) / (NZ - 1 - 2 * RaycastRenderer.INSET);
        for (Interpolation in : Interpolation.values()) {
            RenderResult img = render(v, RenderMode.AVERAGE, in, 0.02);
            // pixels whose rays enter by the front face and leave by the back one (the box is twice as wide as deep)
            for (int[] p : new int[][] {{30, 30}, {22, 35}, {38, 25}, {27, 27}}) {
                assertEquals(255 * mean / c, grey(img, p[0], p[1]), 1.0, in + " pixel " + p[0] + ", " + p[1]);
            }
        }
        // the slab's plateau, where every sample has the value c: MinIP of the slab in a brighter background
        float[] dark = values(250);
        for (int k = ka; k <= kb; k++) {
            for (int j = 0; j < NY; j++) {
                for (int i = 0; i < NX; i++) {
                    set(dark, i, j, k, c);
                }
            }
        }
        set(dark, 0, 0, 0, 0); // a corner voxel no tested ray comes near, so that the grey map starts at 0
        Volume w = volume(dark);
        for (Interpolation in : Interpolation.values()) {
            RenderResult img = render(w, RenderMode.MINIP, in, 0.3);
            for (int[] p : new int[][] {{30, 30}, {24, 36}}) {
                if (in.kernel() == null) {
                    assertEquals(Math.round(255 * c / 250), grey(img, p[0], p[1]), 0.5, in.toString());
                } else {
                    // the cubic filters ring at the slab's faces, a little below the plateau (Gibbs-like)
                    int g = grey(img, p[0], p[1]);
                    assertTrue(g <= Math.round(255 * c / 250) && g >= Math.round(255 * c / 250) - 10, in + ": " + g);
                }
            }
        }
    }

    @Test
    void minipMeetsTheLowestValueBehindAHigherNegativeOne() {
        // background 50; a slab of -10 near the eye (high z) and one of -100 further on: every ray through the
        // faces has -100 as its minimum, though it meets values at or below 0 long before it
        float[] v = values(50);
        for (int j = 0; j < NY; j++) {
            for (int i = 0; i < NX; i++) {
                for (int k = 14; k <= 16; k++) {
                    set(v, i, j, k, -10);
                }
                for (int k = 3; k <= 5; k++) {
                    set(v, i, j, k, -100);
                }
            }
        }
        Volume vol = volume(v);
        for (Interpolation in : new Interpolation[] {Interpolation.TRILINEAR, Interpolation.CATMULL_ROM}) {
            RenderResult r = render(vol, RenderMode.MINIP, in, 0.5);
            for (int y = SIZE / 2 - 5; y <= SIZE / 2 + 5; y++) {
                for (int x = SIZE / 2 - 5; x <= SIZE / 2 + 5; x++) {
                    assertEquals(0, grey(r, x, y), in + ": the -100 slab's grey at " + x + ", " + y);
                }
            }
        }
    }

    @Test
    void aSingleVoxelAlongTheRayFollowsTheTrilinearProfile() {
        int pi = 20;
        int pj = 20;
        int pk = 10;
        // a bright voxel in zero: the mean along a ray is V ∫ h h h dt / L, integrated here finely
        float bright = 240;
        float[] one = values(0);
        set(one, pi, pj, pk, bright);
        Volume v = volume(one);
        // about five pixels a voxel near the centre, so that several rays cross the voxel's footprint
        int size = 301;
        int centre = size / 2;
        RenderResult avg = render(v, RenderMode.AVERAGE, Interpolation.TRILINEAR, 0.01, size);
        // a dark voxel in a constant background: the minimum along a ray is c − c · max of h h h over the ray
        float c = 200;
        float[] hole = values(c);
        set(hole, pi, pj, pk, 0);
        Volume w = volume(hole);
        RenderResult min = render(w, RenderMode.MINIP, Interpolation.TRILINEAR, 0.01, size);
        RenderResult nearest = render(w, RenderMode.MINIP, Interpolation.NEAREST, 0.01, size);
        assertEquals(0, grey(nearest, centre, centre), "nearest: the ray through the voxel's centre meets its value");
        int checked = 0;
        for (int y = centre - 5; y <= centre + 5; y += 2) {
            for (int x = centre - 5; x <= centre + 5; x++) {
                double[] r = rayOf(v, x, y, size);
                // t where the ray crosses z = nz − 1 − inset and z = inset
                double tIn = (NZ - 1 - RaycastRenderer.INSET - r[2]) / r[5];
                double tOut = (RaycastRenderer.INSET - r[2]) / r[5];
                double integral = 0;
                double peak = 0;
                int n = 100_000;
                double dt = (tOut - tIn) / n;
                for (int s = 0; s < n; s++) {
                    double t = tIn + (s + 0.5) * dt;
                    double w3 = hat(r[0] + t * r[3] - pi) * hat(r[1] + t * r[4] - pj) * hat(r[2] + t * r[5] - pk);
                    integral += w3 * dt;
                    peak = Math.max(peak, w3);
                }
                double mean = bright * integral / (tOut - tIn);
                assertEquals(255 * mean / bright, grey(avg, x, y), 1.0, "average at " + x + ", " + y);
                // samples every 0.01 voxel miss the profile's peak by at most 0.01 · (its slope, at most 1) · c
                double least = c * (1 - peak);
                assertEquals(255 * least / c, grey(min, x, y), 255 * 0.01 + 0.5, "MinIP at " + x + ", " + y);
                checked += peak > 0.2 ? 1 : 0;
            }
        }
        assertTrue(checked >= 9, "rays through the voxel's footprint: " + checked);
        // a ray that passes the voxel by more than a voxel sees only the background
        assertEquals(255, grey(min, centre + 40, centre));
        assertEquals(0, grey(avg, centre + 40, centre));
    }
}
