package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The isosurface mode against the analytic sphere: silhouette, normals, nested transparent shells. */
class IsosurfaceTest {
    private static final int N = 48;
    private static final double C = (N - 1) / 2.0;

    /**
     * The distance from the grid's centre, in world units (spacing 1, origin 0), less {@code offset}:
     * f = |p − c| − offset, negative inside that sphere.
     */
    private static Volume distanceField(double offset) {
        float[] v = new float[N * N * N];
        for (int k = 0; k < N; k++) {
            for (int j = 0; j < N; j++) {
                for (int i = 0; i < N; i++) {
                    v[i + N * (j + N * k)] = (float) (Math.sqrt((i - C) * (i - C) + (j - C) * (j - C) + (k - C) * (k - C)) - offset);
                }
            }
        }
        return new Volume("sphere", DataType.FLOAT, new int[] {N, N, N}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    private static Scene scene() {
        return scene(0);
    }

    private static Scene scene(double offset) {
        return RenderTestSupport.scene(distanceField(offset), RenderTestSupport.flat(1, 1, 1, 0), true);
    }

    /** The nearest t ≥ 0 at which eye + t dir meets the sphere of radius r about the centre, or NaN. */
    private static double hit(double[] eye, double[] dir, double r) {
        double ox = eye[0] - C;
        double oy = eye[1] - C;
        double oz = eye[2] - C;
        double b = ox * dir[0] + oy * dir[1] + oz * dir[2];
        double disc = b * b - (ox * ox + oy * oy + oz * oz - r * r);
        return disc < 0 ? Double.NaN : -b - Math.sqrt(disc);
    }

    /** The distance from the sphere's centre to the ray: the ray meets the sphere iff it is below r. */
    private static double missDistance(double[] eye, double[] dir) {
        double ox = C - eye[0];
        double oy = C - eye[1];
        double oz = C - eye[2];
        double b = ox * dir[0] + oy * dir[1] + oz * dir[2];
        return Math.sqrt(Math.max(0, ox * ox + oy * oy + oz * oz - b * b));
    }

    private static double grey(int argb) {
        return ((argb >> 8) & 0xFF) / 255.0;
    }

    /**
     * At random views: every pixel whose ray passes more than one pixel's width (measured at the sphere's
     * distance) inside the analytic silhouette is lit, every one more than that outside is black; and
     * inside, away from the rim, the grey level is k_a + k_d c + k_s c^n with c = |N·V| of the analytic
     * normal at the analytic hit, within 0.02 (5 of 255 levels).
     */
    @Test
    void aSpheresDistanceFieldGivesItsSilhouetteAndNormalsAtAnyView() {
        assertTheSphereOfRadius15(scene(), 15, 0);
    }

    /**
     * The same sphere as the zero level set of the signed distance field |p − c| − 15, at a step of 2 voxels:
     * the values either side of a crossing have opposite signs, so the refinement's secant divides by their
     * difference, nearly twice their size, where their sum is near 0.
     */
    @Test
    void aSignedDistanceFieldsZeroLevelSetGivesTheSameSphere() {
        assertTheSphereOfRadius15(scene(15), 0, 2);
    }

    /** The checks of {@link #aSpheresDistanceFieldGivesItsSilhouetteAndNormalsAtAnyView} on the sphere of radius 15 at {@code isovalue}. */
    private static void assertTheSphereOfRadius15(Scene scene, double isovalue, double step) {
        double radius = 15;
        RenderSettings s = RenderSettings.builder().mode(RenderMode.ISO).step(step).isosurfaces(List.of(Isosurface.at(isovalue))).build();
        int n = 96;
        Random rnd = new Random(12);
        double[] dir = new double[3];
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (int view = 0; view < 5; view++) {
                double az = rnd.nextDouble() * 360;
                double el = rnd.nextDouble() * 160 - 80;
                Camera cam = Camera.resetFor(scene.volume(), az, el, 1);
                int[] img = r.render(scene, cam, n, n, s).argb();
                double[] eye = cam.eye();
                double dist = Math.sqrt(Math.pow(eye[0] - C, 2) + Math.pow(eye[1] - C, 2) + Math.pow(eye[2] - C, 2));
                // one pixel's width in world units at the sphere's centre
                double pixel = 2 * dist * cam.tanHalfFovY() / n;
                int inside = 0;
                double worst = 0;
                for (int y = 0; y < n; y++) {
                    for (int x = 0; x < n; x++) {
                        cam.rayDirection(x, y, n, n, dir);
                        double miss = missDistance(eye, dir);
                        int px = img[y * n + x];
                        String where = "pixel " + x + "," + y + " at azimuth " + az + ", elevation " + el;
                        if (miss < radius - pixel) {
                            assertTrue((px & 0xFFFFFF) != 0, where + " lies inside the silhouette");
                        } else if (miss > radius + pixel) {
                            assertEquals(0, px & 0xFFFFFF, where + " lies outside the silhouette");
                        }
                        if (miss < radius - 3 * pixel) {
                            double t = hit(eye, dir, radius);
                            double c = 0;
                            for (int a = 0; a < 3; a++) {
                                double normal = (eye[a] + t * dir[a] - C) / radius;
                                c += normal * dir[a];
                            }
                            c = Math.abs(c);
                            double expected = litWhite(c);
                            worst = Math.max(worst, Math.abs(grey(px) - expected));
                            inside++;
                        }
                    }
                }
                assertTrue(inside > 500, "the test looks at the sphere's inside: " + inside);
                assertTrue(worst < 0.02, "shading off the analytic normal's by " + worst + " at azimuth " + az + ", elevation " + el);
            }
        }
    }

    /**
     * Two nested shells, the outer red at opacity 0.5, the inner blue and opaque, seen at the centre pixel
     * (its ray through the centre, so c = 1 on both): outer lit (1, 0.2, 0.2) at weight 0.5, inner lit
     * (0.2, 0.2, 1) at weight (1 − 0.5) · 1, so (0.6, 0.2, 0.6).
     */
    @Test
    void nestedTransparentShellsCompositeFrontToBackAtTheCentre() {
        Scene scene = scene();
        RenderSettings s = RenderSettings.builder().mode(RenderMode.ISO)
                .isosurfaces(List.of(new Isosurface(9, 0, 0, 1, 1), new Isosurface(18, 1, 0, 0, 0.5))).build();
        int n = 41;
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (double[] view : new double[][] {{0, 0}, {63, 21}, {200, -50}}) {
                int px = r.render(scene, Camera.resetFor(scene.volume(), view[0], view[1], 1), n, n, s).argb()[20 * n + 20];
                int[] rgb = {(px >> 16) & 0xFF, (px >> 8) & 0xFF, px & 0xFF};
                int[] expected = {Pixels.channel(0.6f), Pixels.channel(0.2f), Pixels.channel(0.6f)};
                for (int a = 0; a < 3; a++) {
                    assertTrue(Math.abs(rgb[a] - expected[a]) <= 1, "channel " + a + ": " + rgb[a] + " vs " + expected[a]);
                }
            }
        }
    }

    @Test
    void theOrderTheSurfacesAreGivenInDoesNotMatter() {
        Scene scene = scene();
        Isosurface inner = new Isosurface(18, 1, 0, 0, 0.5);
        Isosurface outer = new Isosurface(9, 0, 0, 1, 1);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            Camera cam = Camera.resetFor(scene.volume(), 63, 21, 1);
            // cropped through the centre, so that the cut face shows the value inside the inner shell
            for (CropBox crop : new CropBox[] {CropBox.FULL, new CropBox(0, 1, 0, 1, 0, 0.5)}) {
                int[] up = r.render(scene, cam, 41, 41, RenderSettings.builder().mode(RenderMode.ISO).crop(crop)
                        .isosurfaces(List.of(outer, inner)).build()).argb();
                int[] down = r.render(scene, cam, 41, 41, RenderSettings.builder().mode(RenderMode.ISO).crop(crop)
                        .isosurfaces(List.of(inner, outer)).build()).argb();
                org.junit.jupiter.api.Assertions.assertArrayEquals(up, down, crop.toString());
            }
        }
    }

    /**
     * Two surfaces given one value are met at one point, and composited there in the order given: opaque, the
     * first hides the second, so the pair shows as the first alone, in either order.
     */
    @Test
    void twoSurfacesAtOneValueCompositeInTheOrderGiven() {
        Scene scene = scene();
        Isosurface red = new Isosurface(15, 1, 0, 0, 1);
        Isosurface blue = new Isosurface(15, 0, 0, 1, 1);
        Camera cam = Camera.resetFor(scene.volume(), 63, 21, 1);
        RenderSettings.Builder b = RenderSettings.builder().mode(RenderMode.ISO).jitter(0);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            int[] redAlone = r.render(scene, cam, 32, 32, b.isosurfaces(List.of(red)).build()).argb();
            int[] blueAlone = r.render(scene, cam, 32, 32, b.isosurfaces(List.of(blue)).build()).argb();
            assertTrue(!java.util.Arrays.equals(redAlone, blueAlone), "the two surfaces look different");
            assertArrayEquals(redAlone, r.render(scene, cam, 32, 32, b.isosurfaces(List.of(red, blue)).build()).argb(), "red first");
            assertArrayEquals(blueAlone, r.render(scene, cam, 32, 32, b.isosurfaces(List.of(blue, red)).build()).argb(), "blue first");
        }
    }

    @Test
    void theSurfaceIsRefinedBetweenSamplesNotSnappedToThem() {
        // a coarse step of 4 voxels: without refinement the shading would band in steps; the rim, where a
        // ray's chord through the sphere is shorter than a step and so may fall between two samples, is left out
        Scene scene = scene();
        RenderSettings fine = RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(Isosurface.at(15))).step(0.25).build();
        RenderSettings coarse = fine.toBuilder().step(4).build();
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            Camera cam = Camera.resetFor(scene.volume(), 30, 20, 1);
            int[] a = r.render(scene, cam, 48, 48, fine).argb();
            int[] b = r.render(scene, cam, 48, 48, coarse).argb();
            int worst = 0;
            for (int i = 0; i < a.length; i++) {
                if ((a[i] & 0xFFFFFF) == 0 || (b[i] & 0xFFFFFF) == 0) {
                    continue;
                }
                worst = Math.max(worst, Math.abs(((a[i] >> 8) & 0xFF) - ((b[i] >> 8) & 0xFF)));
            }
            assertTrue(worst <= 3, "a step of 4 voxels changes a pixel by " + worst + " levels");
        }
    }

    @Test
    void oneThreadGivesTheImageOfTwo() {
        Scene scene = scene();
        RenderSettings s = RenderSettings.builder().mode(RenderMode.ISO).jitter(0.5)
                .isosurfaces(List.of(new Isosurface(9, 0, 0, 1, 1), new Isosurface(18, 1, 0, 0, 0.5))).build();
        try (RaycastRenderer one = new RaycastRenderer(1); RaycastRenderer two = new RaycastRenderer(2)) {
            Camera cam = Camera.resetFor(scene.volume(), 40, 25, 1.3);
            assertArrayEquals(one.render(scene, cam, 70, 54, s).argb(), two.render(scene, cam, 70, 54, s).argb());
        }
    }
    /** k_a + k_d c + k_s c^n: a white opaque surface lit at the eye, c = |N·V|. */
    private static double litWhite(double c) {
        Phong p = Phong.DEFAULT;
        return p.ambient() + p.diffuse() * c + p.specular() * Math.pow(c, p.shininess());
    }

    /**
     * The sphere's distance field cut in half on each axis, from either side, seen from the side cut away: where a
     * ray enters the kept half through the cut face at a point outside the sphere (at or above the isovalue: the
     * inside of the surface), the face is drawn white, lit with the face's normal (c = |dir| along the cut axis);
     * the volume's own faces, also at or above the isovalue, are never drawn as faces. The eye is set off the cut
     * axis by a tilt, so that c differs from face to face.
     */
    @Test
    void aCropFaceOnEveryAxisAndSideIsLitWithItsOwnNormal() {
        Scene scene = scene();
        int n = 64;
        double[] dir = new double[3];
        double[] tilt = {0.45, 0.3, 0.35};
        double mid = C;
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (int axis = 0; axis < 3; axis++) {
                for (int side : new int[] {-1, 1}) {
                    // keep the half on side -side, look from side `side`
                    double[] f = {0, 1, 0, 1, 0, 1};
                    f[2 * axis + (side > 0 ? 1 : 0)] = 0.5;
                    CropBox crop = new CropBox(f[0], f[1], f[2], f[3], f[4], f[5]);
                    double[] eye = new double[3];
                    for (int a = 0; a < 3; a++) {
                        eye[a] = C + 150 * (a == axis ? side : tilt[a]);
                    }
                    double[] upHint = axis == 1 ? new double[] {0, 0, 1} : new double[] {0, 1, 0};
                    Camera cam = Camera.lookAt(eye, new double[] {C, C, C}, upHint, 30, 1);
                    RenderSettings s = RenderSettings.builder().mode(RenderMode.ISO).crop(crop).jitter(0)
                            .isosurfaces(List.of(Isosurface.at(15))).build();
                    int[] img = r.render(scene, cam, n, n, s).argb();
                    int faces = 0;
                    int ownFaces = 0;
                    double[] lo = new double[3];
                    double[] hi = new double[3];
                    for (int a = 0; a < 3; a++) {
                        lo[a] = f[2 * a] * (N - 1);
                        hi[a] = f[2 * a + 1] * (N - 1);
                    }
                    for (int y = 0; y < n; y++) {
                        for (int x = 0; x < n; x++) {
                            cam.rayDirection(x, y, n, n, dir);
                            double t = (mid - eye[axis]) / dir[axis];
                            boolean onFace = t > 0;
                            double d2 = 0;
                            for (int a = 0; a < 3; a++) {
                                double q = eye[a] + t * dir[a];
                                onFace &= a == axis || (q > 1 && q < N - 2);
                                d2 += (q - C) * (q - C);
                            }
                            String at = "axis " + axis + " side " + side + " pixel " + x + "," + y;
                            double[] span = RenderTestSupport.slab(eye, dir, lo, hi);
                            if (onFace && Math.sqrt(d2) > 15.5) {
                                assertEquals(litWhite(Math.abs(dir[axis])), grey(img[y * n + x]), 0.02, at);
                                faces++;
                            } else if (span[1] > span[0] && Math.abs(eye[axis] + span[0] * dir[axis] - mid) > 0.5
                                    && closest(eye, dir, span) > 16) {
                                assertEquals(0, img[y * n + x] & 0xFFFFFF, at + ": in through the volume's own face, never near the sphere");
                                ownFaces++;
                            }
                        }
                    }
                    assertTrue(faces > 300 && ownFaces > 50, "the faces seen: " + faces + " cut, " + ownFaces + " the volume's own");
                }
            }
        }
    }

    /** The least distance from the sphere's centre of eye + t dir for t in span. */
    private static double closest(double[] eye, double[] dir, double[] span) {
        double t = 0;
        for (int a = 0; a < 3; a++) {
            t += (C - eye[a]) * dir[a];
        }
        t = Math.max(span[0], Math.min(span[1], t));
        double d2 = 0;
        for (int a = 0; a < 3; a++) {
            d2 += Math.pow(eye[a] + t * dir[a] - C, 2);
        }
        return Math.sqrt(d2);
    }

    /**
     * A volume one voxel thick is a solid cut on both sides along its flat axis: where its value is at or above the
     * isovalue it is drawn as a face lit with the flat axis' normal (c = |dir| along it), elsewhere it is black.
     */
    @Test
    void aSheetIsDrawnAsAFaceLitWithItsFlatAxisNormal() {
        int m = 33;
        double mc = (m - 1) / 2.0;
        int size = 48;
        double[] dir = new double[3];
        for (int flat = 0; flat < 3; flat++) {
            int[] dims = {m, m, m};
            dims[flat] = 1;
            float[] v = new float[dims[0] * dims[1] * dims[2]];
            for (int k = 0; k < dims[2]; k++) {
                for (int j = 0; j < dims[1]; j++) {
                    for (int i = 0; i < dims[0]; i++) {
                        double[] q = {i, j, k};
                        double d2 = 0;
                        for (int a = 0; a < 3; a++) {
                            d2 += a == flat ? 0 : (q[a] - mc) * (q[a] - mc);
                        }
                        v[i + dims[0] * (j + dims[1] * k)] = (float) Math.sqrt(d2);
                    }
                }
            }
            Volume sheet = new Volume("sheet", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
            Scene scene = RenderTestSupport.scene(sheet, RenderTestSupport.flat(1, 1, 1, 0), true);
            double[] eye = {mc + 30, mc + 20, mc + 25};
            eye[flat] = 70;
            Camera cam = Camera.lookAt(eye, new double[] {mc, mc, mc}, flat == 1 ? new double[] {0, 0, 1} : new double[] {0, 1, 0}, 30, 1);
            RenderSettings s = RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(Isosurface.at(10))).build();
            int[] img;
            try (RaycastRenderer r = new RaycastRenderer(2)) {
                img = r.render(scene, cam, size, size, s).argb();
            }
            int faces = 0;
            int holes = 0;
            for (int y = 0; y < size; y++) {
                for (int x = 0; x < size; x++) {
                    cam.rayDirection(x, y, size, size, dir);
                    double t = -eye[flat] / dir[flat];
                    boolean onSheet = true;
                    double d2 = 0;
                    for (int a = 0; a < 3; a++) {
                        double q = eye[a] + t * dir[a];
                        onSheet &= a == flat || (q > 0.5 && q < m - 1.5);
                        d2 += a == flat ? 0 : (q - mc) * (q - mc);
                    }
                    String at = "flat axis " + flat + " pixel " + x + "," + y;
                    if (onSheet && Math.sqrt(d2) > 10.5) {
                        assertEquals(litWhite(Math.abs(dir[flat])), grey(img[y * size + x]), 0.02, at);
                        faces++;
                    } else if (onSheet && Math.sqrt(d2) < 9.5) {
                        assertEquals(0, img[y * size + x] & 0xFFFFFF, at + " below the isovalue");
                        holes++;
                    }
                }
            }
            assertTrue(faces > 200 && holes > 50, faces + " on the face, " + holes + " in the hole");
        }
    }
    private static void assertImagesWithin(int[] expected, int[] actual, int levels, String what) {
        for (int p = 0; p < expected.length; p++) {
            for (int shift = 0; shift <= 16; shift += 8) {
                int e = (expected[p] >> shift) & 0xFF;
                int a = (actual[p] >> shift) & 0xFF;
                assertTrue(Math.abs(e - a) <= levels, what + ": pixel " + p + " channel at bit " + shift + ": " + a + " instead of " + e);
            }
        }
    }

    /**
     * Inside is at or above the isovalue: a shell whose values are exactly the isovalue (nearest neighbour, a core of
     * 20 in a shell of 10 in 0) is one surface at its outer edge, as for an isovalue just below 10, with no crossing
     * between the equal samples of the shell, and its cut face (values exactly 10) is drawn. Semi-transparent and
     * at a coarse step, so that every surface crossed, and where, shows.
     */
    @Test
    void valuesExactlyAtTheIsovalueAreInside() {
        float[] v = new float[N * N * N];
        for (int k = 0; k < N; k++) {
            for (int j = 0; j < N; j++) {
                for (int i = 0; i < N; i++) {
                    double d = Math.sqrt((i - C) * (i - C) + (j - C) * (j - C) + (k - C) * (k - C));
                    v[i + N * (j + N * k)] = d < 8 ? 20 : d < 16 ? 10 : 0;
                }
            }
        }
        Volume shell = new Volume("shell", DataType.FLOAT, new int[] {N, N, N}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
        Scene scene = RenderTestSupport.scene(shell, RenderTestSupport.flat(1, 1, 1, 0), true);
        Camera cam = Camera.resetFor(shell, 63, 21, 1);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (CropBox crop : new CropBox[] {CropBox.FULL, new CropBox(0, 1, 0, 1, 0, 0.5)}) {
                RenderSettings.Builder b = RenderSettings.builder().mode(RenderMode.ISO).interpolation(Interpolation.NEAREST)
                        .step(2).jitter(0).crop(crop);
                int[] at = r.render(scene, cam, 48, 48, b.isosurfaces(List.of(new Isosurface(10, 1, 0.6, 0.2, 0.5))).build()).argb();
                int[] below = r.render(scene, cam, 48, 48, b.isosurfaces(List.of(new Isosurface(9.99, 1, 0.6, 0.2, 0.5))).build()).argb();
                assertImagesWithin(below, at, 1, crop.toString());
            }
        }
    }

    /**
     * Compositing stops once the opacity reaches the early-termination threshold, also between two crossings in one
     * step: two shells a voxel apart crossed in one step of 4, the outer (nearer) red at opacity 0.5, the inner blue,
     * with the threshold 0.5, give the image of the red shell alone. The nearer crossing is composited first though the
     * blue isovalue comes first in value.
     */
    @Test
    void compositingStopsAtTheThresholdBetweenCrossingsOfOneStep() {
        Scene scene = scene();
        Isosurface red = new Isosurface(15, 1, 0, 0, 0.5);
        Isosurface blue = new Isosurface(14, 0, 0, 1, 1);
        Camera cam = Camera.resetFor(scene.volume(), 30, 20, 1);
        RenderSettings.Builder b = RenderSettings.builder().mode(RenderMode.ISO).step(4).jitter(0).earlyTermination(0.5);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            int[] both = r.render(scene, cam, 48, 48, b.isosurfaces(List.of(red, blue)).build()).argb();
            int[] alone = r.render(scene, cam, 48, 48, b.isosurfaces(List.of(red)).build()).argb();
            assertArrayEquals(alone, both);
            int lit = 0;
            for (int p : both) {
                lit += Pixels.red(p) > 0 ? 1 : 0;
            }
            assertTrue(lit > 150, "the red shell is seen: " + lit);
        }
    }

    /** A surface of opacity 0 changes nothing: not its crossings, nor the cut face inside it, which shows the next surface out. */
    @Test
    void aSurfaceOfOpacityZeroChangesNothing() {
        Scene scene = scene();
        Camera cam = Camera.resetFor(scene.volume(), 63, 21, 1);
        RenderSettings.Builder b = RenderSettings.builder().mode(RenderMode.ISO).crop(new CropBox(0, 1, 0, 1, 0, 0.5)).jitter(0);
        Isosurface shown = new Isosurface(15, 0.2, 0.9, 0.4, 1);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            int[] alone = r.render(scene, cam, 48, 48, b.isosurfaces(List.of(shown)).build()).argb();
            int[] with = r.render(scene, cam, 48, 48, b.isosurfaces(List.of(shown, new Isosurface(20, 1, 0, 0, 0), new Isosurface(8, 1, 0, 0, 0)))
                    .build()).argb();
            assertArrayEquals(alone, with);
        }
        // nor is it sought: the frame keeps only the surfaces that show, by their opacity as a float (the least
        // double is 0 there, the least float is not)
        Frame f = new Frame(scene, cam, b.isosurfaces(List.of(new Isosurface(20, 1, 0, 0, 0), shown, new Isosurface(8, 1, 0, 0, 0),
                new Isosurface(30, 1, 1, 1, Double.MIN_VALUE), new Isosurface(40, 1, 1, 1, Float.MIN_VALUE))).build(), 48, 48);
        assertArrayEquals(new float[] {15, 40}, f.isoValues);
        assertArrayEquals(new float[] {1, Float.MIN_VALUE}, f.isoAlpha);
    }

    /**
     * A crop slab 3.2e-6 voxel thick across z, inside the solid (a constant 100, the isovalue 50), seen from
     * above: without jitter every ray entering through its top face takes one sample there and draws the cut
     * face; with jitter a ray whose jittered start lies past its span through the slab takes no sample, and
     * shows nothing, not the face of a solid it never samples.
     */
    @Test
    void aRayThatTakesNoSampleInAThinCropSlabDrawsNoFace() {
        Volume v = RenderTestSupport.constant(33, 100);
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(1, 1, 1, 0), true);
        double thin = 1e-7;
        double[] lo = {0, 0, 16};
        double[] hi = {32, 32, 16 + 32 * thin};
        Camera cam = Camera.resetFor(v, 20, 50, 1);
        int n = 48;
        double step = 0.5;
        RenderSettings.Builder b = RenderSettings.builder().mode(RenderMode.ISO).crop(new CropBox(0, 1, 0, 1, 0.5, 0.5 + thin))
                .step(step).seed(7).isosurfaces(List.of(Isosurface.at(50)));
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            int[] plain = r.render(scene, cam, n, n, b.jitter(0).build()).argb();
            int[] jittered = r.render(scene, cam, n, n, b.jitter(1).build()).argb();
            double[] dir = new double[3];
            int throughTop = 0;
            for (int y = 0; y < n; y++) {
                for (int x = 0; x < n; x++) {
                    cam.rayDirection(x, y, n, n, dir);
                    double[] span = RenderTestSupport.slab(cam.eye(), dir, lo, hi);
                    double px = cam.eye()[0] + span[0] * dir[0];
                    double py = cam.eye()[1] + span[0] * dir[1];
                    if (!(span[1] > span[0]) || px < 1 || px > 31 || py < 1 || py > 31) {
                        continue;
                    }
                    String at = "pixel " + x + "," + y;
                    assertTrue(Pixels.green(plain[y * n + x]) > 100, at + ": one sample, at the top face, draws it");
                    if (step * RaycastRenderer.jitterFraction(x, y, 7) > span[1] - span[0] + 1e-9) {
                        assertEquals(0, jittered[y * n + x] & 0xFFFFFF, at + ": its jittered start lies past the slab");
                        throughTop++;
                    }
                }
            }
            assertTrue(throughTop > 250, "rays in through the top face: " + throughTop);
        }
    }
    /**
     * A ramp cut by a crop face just before (rising) or just after (falling) where it crosses the isovalue, seen through
     * the face: with jitter the first sample lies up to a step past the cut, and the surface is still composited once and
     * the face drawn as the value at the cut says, so every lit pixel has the colour it has without jitter. (The face was
     * decided from the first sample: a rising ramp drew the surface twice, 0.3 becoming 0.51, in most pixels.)
     */
    @Test
    void aJitteredRayThroughACutDrawsEachSurfaceOnce() {
        int n = 21;
        for (boolean rising : new boolean[] {true, false}) {
            float[] v = new float[n * n * n];
            for (int k = 0; k < n; k++) {
                for (int j = 0; j < n; j++) {
                    for (int i = 0; i < n; i++) {
                        v[i + n * (j + n * k)] = rising ? i : n - 1 - i;
                    }
                }
            }
            Volume vol = new Volume("ramp", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
            Scene scene = RenderTestSupport.scene(vol, RenderTestSupport.flat(1, 1, 1, 0), true);
            // the cut at x = 5: rising, 5 there and the surface 0.3 further; falling, 15 there (inside) and out 0.2 further
            Isosurface iso = new Isosurface(rising ? 5.3 : 14.8, 1, 1, 1, 0.3);
            Camera cam = Camera.resetFor(vol, -90, 0, 1);
            RenderSettings.Builder b = RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(iso)).step(1).seed(3)
                    .crop(new CropBox(0.25, 1, 0, 1, 0, 1));
            try (RaycastRenderer r = new RaycastRenderer(1)) {
                int[] plain = r.render(scene, cam, 64, 64, b.jitter(0).build()).argb();
                int[] jittered = r.render(scene, cam, 64, 64, b.jitter(1).build()).argb();
                int lit = 0;
                for (int p = 0; p < plain.length; p++) {
                    if ((plain[p] & 0xFFFFFF) != 0 && (jittered[p] & 0xFFFFFF) != 0) {
                        lit++;
                        assertEquals(Pixels.green(plain[p]), Pixels.green(jittered[p]), 3,
                                (rising ? "rising" : "falling") + ", pixel " + p % 64 + "," + p / 64);
                    }
                }
                assertTrue(lit > 1000, "pixels seen through the face: " + lit);
            }
        }
    }
}
