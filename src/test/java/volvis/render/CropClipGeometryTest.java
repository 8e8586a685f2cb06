package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * Where a cropped and clipped box of opaque voxels shows, on an anisotropic grid, against the ray-box and
 * ray-plane intersections computed here in world units: a pixel whose ray passes through the kept region
 * for more than a margin is lit, one whose ray misses it by more than the margin is black.
 */
class CropClipGeometryTest {
    private static final int SIZE = 64;
    private static final double MARGIN = 0.05;

    /** {tNear, tFar} of the ray eye + t dir inside box [lo, hi] and the half-space n . (p - c) <= d (n null: none). */
    private static double[] interval(double[] eye, double[] dir, double[] lo, double[] hi, double[] n, double[] c, double d) {
        double[] box = RenderTestSupport.slab(eye, dir, lo, hi);
        double tNear = box[0];
        double tFar = box[1];
        if (n != null) {
            double a0 = 0;
            double b = 0;
            for (int k = 0; k < 3; k++) {
                a0 += n[k] * (eye[k] - c[k]);
                b += n[k] * dir[k];
            }
            double t = (d - a0) / b;
            if (b > 0) {
                tFar = Math.min(tFar, t);
            } else {
                tNear = Math.max(tNear, t);
            }
        }
        return new double[] {tNear, tFar};
    }

    @Test
    void theCroppedAndClippedBoxShowsWhereItsRaysMeetIt() {
        int[] dims = {21, 17, 13};
        double[] s = {1.25, 1.5, 2};
        float[] v = new float[dims[0] * dims[1] * dims[2]];
        java.util.Arrays.fill(v, 100);
        Volume vol = new Volume("box", DataType.FLOAT, dims, s, new double[] {0, 0, 0}, v);
        Scene scene = RenderTestSupport.scene(vol, RenderTestSupport.flat(1, 1, 1, 1), false);
        CropBox crop = new CropBox(0.2, 0.9, 0.1, 0.7, 0.3, 1.0);
        double[] f0 = {crop.x0(), crop.y0(), crop.z0()};
        double[] f1 = {crop.x1(), crop.y1(), crop.z1()};
        double[] lo = new double[3];
        double[] hi = new double[3];
        double[] centre = new double[3];
        for (int a = 0; a < 3; a++) {
            double e = (dims[a] - 1) * s[a];
            lo[a] = f0[a] * e;
            hi[a] = f1[a] * e;
            centre[a] = 0.5 * e;
        }
        double[] n = {0.6, -0.3, 0.74};
        double len = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double[] unit = {n[0] / len, n[1] / len, n[2] / len};
        double d = 2.5;
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (double[] view : new double[][] {{0, 0}, {35, 20}, {160, -40}, {250, 70}}) {
                for (boolean clipped : new boolean[] {false, true}) {
                    Camera cam = Camera.resetFor(vol, view[0], view[1], 1);
                    RenderSettings.Builder b = RenderSettings.builder().mode(RenderMode.COMPOSITE).crop(crop).jitter(0);
                    if (clipped) {
                        b.clip(new ClipPlane(true, n[0], n[1], n[2], d));
                    }
                    RenderResult img = r.render(scene, cam, SIZE, SIZE, b.build());
                    int lit = 0;
                    int dark = 0;
                    for (int y = 0; y < SIZE; y++) {
                        for (int x = 0; x < SIZE; x++) {
                            double[] dir = new double[3];
                            cam.rayDirection(x, y, SIZE, SIZE, dir);
                            double[] t = interval(cam.eye(), dir, lo, hi, clipped ? unit : null, centre, d);
                            double[] grown = interval(cam.eye(), dir, sub(lo, MARGIN), add(hi, MARGIN), clipped ? unit : null, centre, d + MARGIN);
                            int g = Pixels.green(img.pixel(x, y));
                            String at = "view " + view[0] + "/" + view[1] + (clipped ? " clipped" : "") + " pixel " + x + "," + y;
                            if (t[1] - t[0] > MARGIN) {
                                assertEquals(255, g, 1, at + ": the ray passes through the kept box");
                                lit++;
                            } else if (!(grown[1] >= grown[0])) {
                                assertEquals(0, g, at + ": the ray misses it");
                                dark++;
                            }
                        }
                    }
                    assertTrue(lit > 100 && dark > 100, "both kinds of pixel: " + lit + " lit, " + dark + " dark");
                }
            }
        }
    }

    /**
     * A ray exactly parallel to the clipping plane (the middle column of an odd-sized view straight down z, the
     * plane across x) is kept or dropped whole by the side its eye is on: with the eye on the plane (d = 0, the
     * boundary, which the half-space n . (p - c) <= d includes) the column shows the box; with the eye outside
     * (d = -1) it is opaque black.
     */
    @Test
    void aRayParallelToThePlaneIsKeptOrDroppedByItsEyesSide() {
        int[] dims = {21, 17, 13};
        float[] v = new float[dims[0] * dims[1] * dims[2]];
        java.util.Arrays.fill(v, 100);
        Volume vol = new Volume("box", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
        Scene scene = RenderTestSupport.scene(vol, RenderTestSupport.flat(1, 1, 1, 1), false);
        int size = 65;
        int column = size / 2;
        Camera cam = Camera.resetFor(vol, 0, 0, 1);
        double[] dir = new double[3];
        cam.rayDirection(column, 0, size, size, dir);
        assertEquals(0.0, dir[0], 0.0, "the middle column runs parallel to the plane");
        assertEquals(0.5 * (dims[0] - 1), cam.eye()[0], 0.0, "the eye lies on the plane through the centre");
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (double d : new double[] {0, -1}) {
                RenderSettings s = RenderSettings.builder().mode(RenderMode.COMPOSITE).jitter(0).clip(new ClipPlane(true, 1, 0, 0, d)).build();
                RenderResult img = r.render(scene, cam, size, size, s);
                int lit = 0;
                for (int y = 0; y < size; y++) {
                    cam.rayDirection(column, y, size, size, dir);
                    double[] t = RenderTestSupport.clip(vol, cam.eye(), dir);
                    int p = img.pixel(column, y);
                    if (d < 0) {
                        assertEquals(0xFF000000, p, "row " + y + ": the eye is on the side cut away");
                    } else if (t[1] - t[0] > MARGIN) {
                        assertEquals(255, Pixels.green(p), 1, "row " + y + ": the ray lies in the plane, which is kept");
                        lit++;
                    }
                }
                assertTrue(d < 0 || lit > 10, "the box is seen in the column: " + lit);
            }
        }
    }

    private static double[] sub(double[] a, double m) {
        return new double[] {a[0] - m, a[1] - m, a[2] - m};
    }

    private static double[] add(double[] a, double m) {
        return new double[] {a[0] + m, a[1] + m, a[2] + m};
    }
}
