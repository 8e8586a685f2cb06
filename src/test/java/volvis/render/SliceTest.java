package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction2D;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The slicer's planes: across each axis at a position, and facing the viewer. */
class SliceTest {
    /** value = 10 i + 100 j + 1000 k on an anisotropic grid: a plane across an axis shows that axis' index. */
    private static Volume indexField() {
        int nx = 11;
        int ny = 9;
        int nz = 7;
        float[] v = new float[nx * ny * nz];
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    v[i + nx * (j + ny * k)] = 10 * i + 100 * j + 1000 * k;
                }
            }
        }
        return new Volume("idx", DataType.FLOAT, new int[] {nx, ny, nz}, new double[] {1, 1.5, 2}, new double[] {3, -2, 1}, v);
    }

    private static int[] render(Volume v, Slice s, double az, double el) {
        return render(v, s, Camera.resetFor(v, az, el, 1), 64, Interpolation.NEAREST);
    }

    private static int[] render(Volume v, Slice s, Camera cam, int size, Interpolation in) {
        Scene scene = new Scene(v, null, RenderTestSupport.flat(1, 1, 1, 1), new TransferFunction2D(List.of()));
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            return r.render(scene, cam, size, size,
                    RenderSettings.builder().mode(RenderMode.SLICER).interpolation(in).slice(s)
                            // the volume's whole range, which grey() inverts: these tests are of the plane, not the window
                            .window(new ColourWindow(v.min(), v.max())).build()).argb();
        }
    }

    /** The grey level of {@code value} in the grey map over the volume's [min, max]. */
    private static int grey(Volume v, double value) {
        return Pixels.channel((float) ((value - v.min()) / (v.max() - v.min())));
    }

    /** The field of {@link #indexField} at voxel coordinates q (trilinear reproduces it exactly). */
    private static double indexValue(double[] q) {
        return 10 * q[0] + 100 * q[1] + 1000 * q[2];
    }

    /**
     * Each lit pixel of a view-aligned plane at an oblique view shows the field where its ray meets the plane
     * n . p = m0 + position (m1 - m0), n the view direction and [m0, m1] the range of n . p over the box's eight
     * corners (0 the nearest corner, 1 the farthest); a ray that meets the plane well inside the box is lit,
     * one that meets it well outside is black.
     */
    @Test
    void anObliqueViewAlignedPlaneLiesAtItsPositionThroughTheBoxsDepth() {
        Volume v = indexField();
        double[] o = v.origin();
        double[] e = v.extent();
        int[] n = v.dims();
        double[] sp = v.spacing();
        int size = 64;
        double[] dir = new double[3];
        for (double[] view : new double[][] {{35, 25}, {-120, -40}}) {
            Camera cam = Camera.resetFor(v, view[0], view[1], 1);
            double[] fwd = cam.forward();
            double m0 = Double.POSITIVE_INFINITY;
            double m1 = Double.NEGATIVE_INFINITY;
            for (int c = 0; c < 8; c++) {
                double m = 0;
                for (int a = 0; a < 3; a++) {
                    m += fwd[a] * (o[a] + ((c >> a) & 1) * e[a]);
                }
                m0 = Math.min(m0, m);
                m1 = Math.max(m1, m);
            }
            for (double pos : new double[] {0.25, 0.8}) {
                int[] img = render(v, new Slice(Slice.Axis.VIEW, pos), cam, size, Interpolation.TRILINEAR);
                double target = m0 + pos * (m1 - m0);
                int lit = 0;
                int dark = 0;
                for (int y = 0; y < size; y++) {
                    for (int x = 0; x < size; x++) {
                        cam.rayDirection(x, y, size, size, dir);
                        double[] q = voxelWhereTheRayMeets(cam.eye(), dir, fwd, target, o, sp);
                        String at = "view " + view[0] + "/" + view[1] + " position " + pos + " pixel " + x + "," + y;
                        if (inside(q, n, 0.05)) {
                            assertEquals(grey(v, indexValue(q)), img[y * size + x] & 0xFF, 1.0, at);
                            lit++;
                        } else if (!inside(q, n, -0.05)) {
                            assertEquals(0, img[y * size + x] & 0xFFFFFF, at + " meets the plane outside the box");
                            dark++;
                        }
                    }
                }
                assertTrue(lit > 300 && dark > 300, lit + " lit, " + dark + " dark");
            }
        }
    }

    /** The voxel coordinates at which eye + t dir meets the plane n . p = target (world). */
    private static double[] voxelWhereTheRayMeets(double[] eye, double[] dir, double[] n, double target, double[] o, double[] sp) {
        double t = (target - Camera.dot(n, eye)) / Camera.dot(n, dir);
        double[] q = new double[3];
        for (int a = 0; a < 3; a++) {
            q[a] = (eye[a] + t * dir[a] - o[a]) / sp[a];
        }
        return t > 0 ? q : new double[] {Double.NaN, Double.NaN, Double.NaN};
    }

    /** Whether q lies in [m, n − 1 − m] on every axis longer than one voxel (NaN: no). */
    private static boolean inside(double[] q, int[] n, double m) {
        for (int a = 0; a < 3; a++) {
            if (n[a] > 1 && !(q[a] >= m && q[a] <= n[a] - 1 - m)) {
                return false;
            }
        }
        return true;
    }

    /**
     * A volume one voxel thick, sliced across its flat axis (the plane is the sheet, at any position) and seen at
     * a slant, shows the sheet's values where each ray crosses it: at a scale of a thousandth, of one and of
     * hundreds of world units per voxel, where the ray's distances to the plane and to the sheet, computed
     * different ways, agree only to rounding of their size.
     */
    @Test
    void aSheetSlicedAcrossItsFlatAxisShowsItsValuesAtEveryScale() {
        int size = 48;
        double[] dir = new double[3];
        for (int flat = 0; flat < 3; flat++) {
            for (double scale : new double[] {1e-3, 1, 300}) {
                int[] n = {9, 7, 8};
                n[flat] = 1;
                double[] sp = {1.3 * scale, 0.8 * scale, scale};
                double[] o = {5 * scale, -3 * scale, 2 * scale};
                float[] values = new float[n[0] * n[1] * n[2]];
                for (int k = 0; k < n[2]; k++) {
                    for (int j = 0; j < n[1]; j++) {
                        for (int i = 0; i < n[0]; i++) {
                            values[i + n[0] * (j + n[1] * k)] = (float) sheetValue(new double[] {i, j, k});
                        }
                    }
                }
                Volume v = new Volume("sheet", DataType.FLOAT, n, sp, o, values);
                Slice.Axis axis = Slice.Axis.values()[flat + 1];
                // seen at a slant: 40 degrees off the sheet's normal
                Camera cam = flat == 0 ? Camera.resetFor(v, 50, 10, 1) : flat == 1 ? Camera.resetFor(v, 20, 50, 1) : Camera.resetFor(v, 30, 25, 1);
                double[] normal = new double[3];
                normal[flat] = 1;
                int[] img = render(v, new Slice(axis, 0.37), cam, size, Interpolation.TRILINEAR);
                int lit = 0;
                for (int y = 0; y < size; y++) {
                    for (int x = 0; x < size; x++) {
                        cam.rayDirection(x, y, size, size, dir);
                        double[] q = voxelWhereTheRayMeets(cam.eye(), dir, normal, o[flat], o, sp);
                        q[flat] = 0;
                        String at = axis + " sheet at scale " + scale + ", pixel " + x + "," + y;
                        int px = img[y * size + x];
                        if (inside(q, n, 0.02)) {
                            assertEquals(grey(v, sheetValue(q)), px & 0xFF, 1.0, at);
                            lit++;
                        } else if (!inside(q, n, -0.02)) {
                            assertEquals(0, px & 0xFFFFFF, at + " misses the sheet");
                        }
                    }
                }
                assertTrue(lit > 300, axis + " at scale " + scale + ": " + lit + " lit");
            }
        }
    }

    /** A field linear in the voxel indices (so trilinear reproduces it), rising on every axis. */
    private static double sheetValue(double[] q) {
        return 20 + 3 * q[0] + 5 * q[1] + 7 * q[2];
    }

    /**
     * The slicer's image is opaque (RenderResult's contract), its misses black, whichever way a ray misses the
     * plane: the plane behind the eye (an edge-on plane, the rays on its far side from the eye), met outside the
     * box, or the ray exactly parallel to it (the middle column of an odd-sized view straight down z, across x).
     */
    @Test
    void everyMissIsOpaqueBlack() {
        Volume v = indexField();
        int size = 65;
        Camera cam = Camera.resetFor(v, 0, 0, 1);
        double[] dir = new double[3];
        cam.rayDirection(size / 2, 10, size, size, dir);
        assertEquals(0.0, dir[0], 0.0, "the middle column runs parallel to a plane across x");
        for (double pos : new double[] {0.3, 0.5}) {
            int[] img = render(v, new Slice(Slice.Axis.X, pos), cam, size, Interpolation.NEAREST);
            int black = 0;
            for (int p : img) {
                assertEquals(0xFF, p >>> 24, "opaque: " + Integer.toHexString(p));
                black += (p & 0xFFFFFF) == 0 ? 1 : 0;
            }
            assertTrue(black > size * size / 2, "an edge-on plane leaves most of the view black: " + black);
        }
    }

    /**
     * An eye inside the volume on the plane itself meets the plane at its own position (t = 0, which the plane's
     * t >= 0 includes) on every ray that is not parallel to it: the whole view is the value there.
     */
    @Test
    void anEyeOnThePlaneSeesTheValueAtItsOwnPosition() {
        Volume v = indexField();
        // the box's centre, voxel (5, 4, 3), lies on the plane across x at 0.5
        double[] centre = v.localCentre();
        Camera cam = Camera.lookAt(centre, new double[] {centre[0] + 1, centre[1] + 0.3, centre[2] + 0.2}, new double[] {0, 1, 0}, 60, 1);
        int expected = grey(v, indexValue(new double[] {5, 4, 3}));
        for (int p : render(v, new Slice(Slice.Axis.X, 0.5), cam, 16, Interpolation.TRILINEAR)) {
            assertEquals(expected, p & 0xFF, 1.0, "the value at the eye");
        }
    }

    /**
     * The plane is kept where the ray meets it within the clipped span widened by the rounding tolerance,
     * 1e-9 (tExit + 1) world units, at either end, the tolerance included: an axial plane just above a crop
     * box's top (met that far before the ray's entry) or just below its bottom (that far past its exit) shows,
     * one double further does not. The ray runs straight down z from z = 32 through a constant 100 (white in
     * the grey map) cropped to z in [4, 8], entering at t = 24 and leaving at 28; the plane at voxel 32 − t
     * is met at exactly t, as every number here is exact in double.
     */
    @Test
    void aPlaneMetExactlyAtTheToleranceBeyondTheSpanIsKept() {
        Volume v = RenderTestSupport.constant(17, 100);
        Scene scene = new Scene(v, null, RenderTestSupport.flat(1, 1, 1, 1), new TransferFunction2D(List.of()));
        Camera down = Camera.lookAt(new double[] {8, 8, 32}, new double[] {8, 8, 0}, new double[] {0, 1, 0}, 30, 1);
        double tEnter = 24;
        double tExit = 28;
        double tolerance = 1e-9 * (tExit + 1);
        double first = tEnter - tolerance;
        double last = tExit + tolerance;
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            // {t at which the plane is met, shown (1) or not (0)}
            double[][] planes = {{first, 1}, {Math.nextDown(first), 0}, {last, 1}, {Math.nextUp(last), 0}, {26, 1}};
            for (double[] plane : planes) {
                double z = 32 - plane[0];
                RenderSettings s = RenderSettings.builder().mode(RenderMode.SLICER).crop(new CropBox(0, 1, 0, 1, 0.25, 0.5))
                        .slice(new Slice(Slice.Axis.Z, z / 16)).build();
                int p = r.render(scene, down, 1, 1, s).pixel(0, 0);
                assertEquals(plane[1] > 0 ? 0xFFFFFFFF : 0xFF000000, p, "the plane met at t = " + plane[0] + ": " + Integer.toHexString(p));
            }
        }
    }

    @Test
    void anAxialSliceShowsTheValuesOfItsPlane() {
        Volume v = indexField();
        for (double pos : new double[] {0, 0.5, 1}) {
            int k = (int) Math.round(pos * 6);
            // seen from +z (face on), every lit pixel lies on plane k: its value's thousands are k
            int[] img = render(v, new Slice(Slice.Axis.Z, pos), 0, 0);
            int lit = 0;
            for (int p : img) {
                int grey = p & 0xFF;
                if (grey == 0) {
                    continue;
                }
                lit++;
                double value = grey / 255.0 * (v.max() - v.min()) + v.min();
                assertEquals(k, Math.floor(value / 1000 + 1e-6), 0.0, "axial slice at " + pos + " shows plane " + k + ": value " + value);
            }
            assertTrue(lit > 400, "the slice fills part of the view: " + lit);
        }
    }

    @Test
    void sagittalAndCoronalSlicesSeenEdgeOnAndFaceOn() {
        Volume v = indexField();
        // a sagittal plane seen from +z is a line; from +x it fills the view
        int edge = count(render(v, new Slice(Slice.Axis.X, 0.3), 0, 0));
        int face = count(render(v, new Slice(Slice.Axis.X, 0.3), 90, 0));
        assertTrue(edge < 120 && face > 400, "edge on " + edge + ", face on " + face);
        int coronal = count(render(v, new Slice(Slice.Axis.Y, 0.7), 0, 89));
        assertTrue(coronal > 400, "a coronal plane seen from +y fills the view: " + coronal);
    }

    @Test
    void theViewAlignedSliceMovesThroughTheVolume() {
        Volume v = indexField();
        // from +z, the view-aligned plane at 0 is the near face (k = 6), at 1 the far face (k = 0)
        assertEquals(6, planeIndex(v, render(v, new Slice(Slice.Axis.VIEW, 0.02), 0, 0)));
        assertEquals(0, planeIndex(v, render(v, new Slice(Slice.Axis.VIEW, 0.98), 0, 0)));
        assertEquals(3, planeIndex(v, render(v, Slice.CENTRE, 0, 0)));
    }

    private static int planeIndex(Volume v, int[] img) {
        int p = img[32 * 64 + 32] & 0xFF;
        double value = p / 255.0 * (v.max() - v.min()) + v.min();
        return (int) Math.floor(value / 1000 + 1e-6);
    }

    private static int count(int[] img) {
        int n = 0;
        for (int p : img) {
            n += (p & 0xFFFFFF) != 0 ? 1 : 0;
        }
        return n;
    }
}
