package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import volvis.TestData;
import volvis.io.VolumeIO;
import volvis.volume.Volume;

/** The crop box and the clipping plane, in every mode, against the box's projection and closed forms. */
class CropTest {
    private static final int N = 33;
    private static final double[][] VIEWS = {{0, 0}, {90, 0}, {35, 20}, {200, -40}, {300, 70}};

    /** A constant cube of 100, opaque white in the transfer function: every ray that meets what is kept is white. */
    private static Scene cube() {
        return RenderTestSupport.scene(RenderTestSupport.constant(N, 100), RenderTestSupport.flat(1, 1, 1, 1), true);
    }

    /**
     * Cropped to x in [0, 0.5] (voxels 0 to 16 of 32), every mode that shows a constant volume (all but the
     * 2D transfer function, which sees no gradient, and the isosurfaces, which find no crossing) lights
     * exactly the pixels whose ray meets that half box, and no other; only rays within 0.01 voxel of its
     * edges are left out.
     */
    @Test
    void aConstantCubeCroppedToHalfAlongXShowsExactlyTheHalf() {
        Scene scene = cube();
        CropBox half = new CropBox(0, 0.5, 0, 1, 0, 1);
        double[] lo = {0, 0, 0};
        double[] hi = {16, 32, 32};
        int n = 48;
        double[] dir = new double[3];
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (RenderMode m : new RenderMode[] {RenderMode.COMPOSITE, RenderMode.MIP, RenderMode.MINIP, RenderMode.AVERAGE}) {
                for (double[] view : VIEWS) {
                    Camera cam = Camera.resetFor(scene.volume(), view[0], view[1], 1);
                    int[] img = r.render(scene, cam, n, n, RenderSettings.builder().mode(m).crop(half).build()).argb();
                    int lit = 0;
                    for (int y = 0; y < n; y++) {
                        for (int x = 0; x < n; x++) {
                            cam.rayDirection(x, y, n, n, dir);
                            double[] t = RenderTestSupport.slab(cam.eye(), dir, lo, hi);
                            if (Math.abs(t[1] - t[0]) < 0.01) {
                                continue;
                            }
                            boolean meets = t[1] > t[0];
                            String where = m.label() + " pixel " + x + "," + y + " at " + view[0] + ", " + view[1];
                            assertEquals(meets, (img[y * n + x] & 0xFFFFFF) != 0, where);
                            lit += meets ? 1 : 0;
                        }
                    }
                    assertTrue(lit > 100, "the half box shows: " + lit);
                }
            }
        }
    }

    /**
     * The plane x = centre, normal +x, offset 0, keeps the half towards −x: the image of the crop to
     * x in [0, 0.5]; the opposite normal keeps the other half, and the two halves' lit pixels together are
     * the whole cube's.
     */
    @Test
    void theClippingPlaneRemovesTheSideItsNormalPointsTo() {
        Scene scene = cube();
        RenderSettings plain = RenderSettings.builder().build();
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (double[] view : VIEWS) {
                Camera cam = Camera.resetFor(scene.volume(), view[0], view[1], 1);
                int[] cropped = r.render(scene, cam, 40, 40, plain.toBuilder().crop(new CropBox(0, 0.5, 0, 1, 0, 1)).build()).argb();
                int[] clipped = r.render(scene, cam, 40, 40, plain.toBuilder().clip(new ClipPlane(true, 1, 0, 0, 0)).build()).argb();
                int[] other = r.render(scene, cam, 40, 40, plain.toBuilder().clip(new ClipPlane(true, -2, 0, 0, 0)).build()).argb();
                int[] whole = r.render(scene, cam, 40, 40, plain).argb();
                assertArrayEquals(cropped, clipped, "at " + view[0] + ", " + view[1]);
                for (int i = 0; i < whole.length; i++) {
                    boolean either = (clipped[i] & 0xFFFFFF) != 0 || (other[i] & 0xFFFFFF) != 0;
                    assertEquals((whole[i] & 0xFFFFFF) != 0, either, "pixel " + i + " at " + view[0] + ", " + view[1]);
                }
            }
            // an offset past the box keeps all of it, one before it keeps nothing
            Camera cam = Camera.resetFor(scene.volume(), 35, 20, 1);
            assertArrayEquals(r.render(scene, cam, 40, 40, plain).argb(),
                    r.render(scene, cam, 40, 40, plain.toBuilder().clip(new ClipPlane(true, 0, 1, 1, 30)).build()).argb());
            int[] none = r.render(scene, cam, 40, 40, plain.toBuilder().clip(new ClipPlane(true, 0, 1, 1, -30)).build()).argb();
            for (int p : none) {
                assertEquals(0, p & 0xFFFFFF);
            }
        }
    }

    /**
     * Seen from +x, the cube cropped to x in [0, 0.5] is entered through the crop face: shaded, its centre
     * pixel (the ray along −x, so c = |N·L| = 1) is white lit as k_a + k_d + k_s = 1, where the gradient of
     * a constant volume (zero) would give k_a + k_d = 0.8; the same for an isosurface below the value, whose
     * solid the cut opens, and for the clipping plane's face.
     */
    @Test
    void theFaceACutOpensIsLitWithTheCutsNormal() {
        Scene scene = cube();
        int n = 41;
        int centre = 20 * n + 20;
        Camera cam = Camera.resetFor(scene.volume(), 90, 0, 1);
        CropBox half = new CropBox(0, 0.5, 0, 1, 0, 1);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            RenderSettings shaded = RenderSettings.builder().shading(true).build();
            assertEquals(Pixels.channel(0.8f), Pixels.green(r.render(scene, cam, n, n, shaded).argb()[centre]), "uncut: no normal");
            assertEquals(255, Pixels.green(r.render(scene, cam, n, n, shaded.toBuilder().crop(half).build()).argb()[centre]));
            assertEquals(255, Pixels.green(r.render(scene, cam, n, n,
                    shaded.toBuilder().clip(new ClipPlane(true, 1, 0, 0, 0)).build()).argb()[centre]));
            RenderSettings iso = RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(Isosurface.at(50))).build();
            assertEquals(0, r.render(scene, cam, n, n, iso).argb()[centre] & 0xFFFFFF, "no crossing, no cut: nothing");
            assertEquals(255, Pixels.green(r.render(scene, cam, n, n, iso.toBuilder().crop(half).build()).argb()[centre]));
        }
    }

    /**
     * The kept region is closed: an eye exactly on a crop face (x, y or z) or on the clipping plane, looking
     * straight in, is inside it, so its ray enters through no face and its first sample is lit by the
     * gradient (zero in the constant cube: k_a + k_d = 0.8), not as the cut's face (k_a + k_d + k_s = 1,
     * as for the same eye one voxel further out). The eye, the faces and the ray's direction are exact
     * in double (a one-pixel image looks along its camera's axis), so the entry distance is exactly 0.
     */
    @Test
    void anEyeExactlyOnACutFaceIsInsideTheKeptBoxAndSeesNoFace() {
        Scene scene = cube();
        // voxels 8 to 24 of 32 on every axis: the low faces at 8, and the plane z = centre + 4 = 20 keeps z <= 20
        CropBox middle = new CropBox(0.25, 0.75, 0.25, 0.75, 0.25, 0.75);
        ClipPlane clip = new ClipPlane(true, 0, 0, 1, 4);
        RenderSettings shaded = RenderSettings.builder().shading(true).jitter(0).build();
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (int a = 0; a < 4; a++) {
                // a = 0, 1, 2: in through the low crop face of that axis; 3: in through the clipping plane, along -z
                int axis = Math.min(a, 2);
                double sign = a == 3 ? -1 : 1;
                double onFace = a == 3 ? 20 : 8;
                RenderSettings s = a == 3 ? shaded.toBuilder().clip(clip).build() : shaded.toBuilder().crop(middle).build();
                for (double back : new double[] {0, 1}) {
                    double[] eye = {16, 16, 16};
                    eye[axis] = onFace - sign * back;
                    double[] centre = eye.clone();
                    centre[axis] += sign * 5;
                    Camera cam = Camera.lookAt(eye, centre, axis == 1 ? new double[] {0, 0, 1} : new double[] {0, 1, 0}, 30, 1);
                    int g = Pixels.green(r.render(scene, cam, 1, 1, s).pixel(0, 0));
                    String what = (a == 3 ? "the clipping plane" : "the crop face across axis " + axis) + ", eye " + back + " out";
                    assertEquals(back == 0 ? Pixels.channel(0.8f) : 255, g, what);
                }
            }
        }
    }

    @Test
    void oneThreadGivesTheImageOfTwoWithCropping() {
        Volume head = volvis.volume.Phantoms.sheppLoganHead(48);
        Scene scene = RenderTestSupport.scene(head, volvis.tf.TransferFunction.defaultFor(head), true);
        try (RaycastRenderer one = new RaycastRenderer(1); RaycastRenderer two = new RaycastRenderer(2)) {
            for (RenderMode m : RenderMode.values()) {
                RenderSettings s = RenderSettings.builder().mode(m).shading(true).jitter(0.5).crop(new CropBox(0.1, 0.8, 0.2, 0.9, 0, 0.6))
                        .clip(new ClipPlane(true, 1, 1, 0, 3)).build();
                Camera cam = Camera.resetFor(head, 40, 25, 1.3);
                assertArrayEquals(one.render(scene, cam, 70, 54, s).argb(), two.render(scene, cam, 70, 54, s).argb(), m.label());
            }
        }
    }

    /** The brain's MinIP is one colour (every ray meets the zero background); inside an interior box it is not. */
    @Test
    void minipOfTheBrainCroppedToAnInteriorBoxIsNoLongerFlat() throws Exception {
        Volume v = VolumeIO.read(TestData.dataset("fld/mni-t1.fld"));
        Scene scene = RenderTestSupport.scene(v, volvis.tf.TransferFunction.defaultFor(v), false);
        Camera cam = Camera.resetFor(v, 0, 0, 1);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            RenderSettings s = RenderSettings.builder().mode(RenderMode.MINIP).build();
            Set<Integer> whole = colours(r.render(scene, cam, 64, 64, s).argb());
            Set<Integer> inner = colours(r.render(scene, cam, 64, 64, s.toBuilder().crop(new CropBox(0.35, 0.65, 0.35, 0.65, 0.35, 0.65))
                    .build()).argb());
            assertEquals(1, whole.size(), "uncropped, every pixel is the background's minimum (black in grey)");
            assertTrue(inner.size() > 10, "cropped: " + inner.size() + " colours");
            assertNotEquals(whole, inner);
        }
    }

    private static Set<Integer> colours(int[] img) {
        Set<Integer> s = new HashSet<>();
        for (int p : img) {
            s.add(p);
        }
        return s;
    }
}
