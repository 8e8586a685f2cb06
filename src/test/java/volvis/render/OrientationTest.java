package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.DataType;
import volvis.volume.GradientVolume;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * Direction cosines: data stored with flipped or permuted axes, with the direction that says so,
 * is the same object in the world and renders the same pixels as the data stored plainly.
 */
class OrientationTest {
    private static final int NX = 30;
    private static final int NY = 22;
    private static final int NZ = 26;
    private static final double[] SPACING = {1, 1.25, 0.8};
    private static final double[] ORIGIN = {-3, 5, 2};

    /**
     * An asymmetric object: two off-centre balls of different sizes and values, smooth edges, in a
     * background of 40 with a dark hollow elsewhere, so that a minimum along the ray shows something too.
     */
    private static float f(double x, double y, double z) {
        double a = Math.sqrt(sq(x - 9) + sq(y - 14) + sq(z - 9)) / 7;
        double b = Math.sqrt(sq(x - 21) + sq(y - 9) + sq(z - 13)) / 5;
        double c = Math.sqrt(sq(x - 17) + sq(y - 15) + sq(z - 19)) / 4;
        return (float) (40 + 200 * Math.max(0, 1 - a * a) + 120 * Math.max(0, 1 - b * b) - 40 * Math.max(0, 1 - c * c));
    }

    private static double sq(double d) {
        return d * d;
    }

    /** The object sampled at world positions of a grid: worldFromVoxel of each voxel, evaluated in plain world units. */
    private static Volume sampled(Grid g) {
        float[] v = new float[(int) g.voxelCount()];
        for (int k = 0; k < g.nz(); k++) {
            for (int j = 0; j < g.ny(); j++) {
                for (int i = 0; i < g.nx(); i++) {
                    double[] w = g.worldFromVoxel(i, j, k);
                    v[i + g.nx() * (j + g.ny() * k)] = f(w[0] - ORIGIN[0], (w[1] - ORIGIN[1]) / SPACING[1], (w[2] - ORIGIN[2]) / SPACING[2]);
                }
            }
        }
        return new Volume("o", DataType.FLOAT, g, v);
    }

    private static Volume plain() {
        return sampled(Grid.of(new int[] {NX, NY, NZ}, SPACING, ORIGIN));
    }

    /** Stored with x reversed: voxel 0 at the far x face, the x axis pointing along world −x. */
    private static Volume flippedX() {
        double[] o = {ORIGIN[0] + (NX - 1) * SPACING[0], ORIGIN[1], ORIGIN[2]};
        return sampled(new Grid(new int[] {NX, NY, NZ}, SPACING, o, new double[] {-1, 0, 0, 0, 1, 0, 0, 0, 1}));
    }

    /** Stored with the axes permuted: grid x runs along world z, grid y along world x, grid z along world −y. */
    private static Volume permuted() {
        double[] o = {ORIGIN[0], ORIGIN[1] + (NY - 1) * SPACING[1], ORIGIN[2]};
        double[] d = {0, 1, 0, 0, 0, -1, 1, 0, 0};
        return sampled(new Grid(new int[] {NZ, NX, NY}, new double[] {SPACING[2], SPACING[0], SPACING[1]}, o, d));
    }

    private static Scene scene(Volume v) {
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)),
                new ControlPoint(60, new TFColor(0.9, 0.5, 0.2, 0)), new ControlPoint(120, new TFColor(0.9, 0.6, 0.3, 0.3)),
                new ControlPoint(330, new TFColor(1, 1, 0.9, 0.9))));
        GradientVolume g = GradientVolume.of(v);
        TransferFunction2D t2 = new TransferFunction2D(List.of(new TriangleWidget(150, 3.0, 0.6, 1, 0.8, 0.6)));
        return new Scene(v, g, tf, t2);
    }

    @Test
    void gridsOfTheThreeStoragesCoverTheSameWorldBox() {
        double[] b = plain().grid().worldBounds();
        for (Volume v : List.of(flippedX(), permuted())) {
            double[] c = v.grid().worldBounds();
            for (int i = 0; i < 6; i++) {
                assertEquals(b[i], c[i], 1e-9);
            }
            double[] p = plain().centre();
            double[] q = v.centre();
            for (int a = 0; a < 3; a++) {
                assertEquals(p[a], q[a], 1e-9, "the camera looks at the same centre");
            }
        }
    }

    @Test
    void flippedAndPermutedStorageRendersTheSamePixelsInEveryMode() {
        Scene plain = scene(plain());
        double[][] views = {{0, 0}, {90, 0}, {35, 25}, {200, -40}};
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (Volume other : List.of(flippedX(), permuted())) {
                Scene s = scene(other);
                for (RenderMode m : RenderMode.values()) {
                    for (boolean shading : new boolean[] {false, true}) {
                        RenderSettings st = RenderSettings.builder().mode(m).shading(shading).build();
                        for (double[] view : views) {
                            Camera cam = Camera.resetFor(plain.volume(), view[0], view[1], 1);
                            int[] a = r.render(plain, cam, 96, 96, st).argb();
                            int[] b = r.render(s, cam, 96, 96, st).argb();
                            String what = m.label() + (shading ? " shaded" : "") + " at " + view[0] + "," + view[1];
                            int lit = 0;
                            for (int i = 0; i < a.length; i++) {
                                lit += (a[i] & 0xFFFFFF) != 0 ? 1 : 0;
                                for (int sh = 0; sh < 24; sh += 8) {
                                    int d = Math.abs((a[i] >> sh & 0xFF) - (b[i] >> sh & 0xFF));
                                    // float rounding of mirrored interpolation weights; a wrong direction moves whole objects
                                    assertTrue(d <= 2, what + ": pixel " + i + " differs by " + d);
                                }
                            }
                            assertTrue(lit > 200, what + " shows the object");
                        }
                    }
                }
            }
        }
    }

    @Test
    void anObliqueGridRendersWhereItsBoxProjects() {
        // turned 30 degrees about z, then tilted 20 degrees about x
        double[] d = RenderTestSupport.obliqueDirection();
        float[] ones = new float[NX * NY * NZ];
        for (int i = 0; i < ones.length; i++) {
            ones[i] = 100 + i % 7; // not constant: the grey map of MIP and the slicer needs a range
        }
        Volume v = new Volume("box", DataType.FLOAT, new Grid(new int[] {NX, NY, NZ}, SPACING, ORIGIN, d), ones);
        Scene scene = new Scene(v, GradientVolume.of(v), RenderTestSupport.flat(1, 1, 1, 0.5), new TransferFunction2D(List.of()));
        Camera cam = Camera.resetFor(v, 0, 0, 1);
        int n = 80;
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (RenderMode m : RenderMode.values()) {
                int[] img = r.render(scene, cam, n, n, RenderSettings.builder().mode(m).shading(true).build()).argb();
                if (m == RenderMode.TF2D) {
                    continue; // no widget: nothing to show, but it must not fail
                }
                // a pixel whose ray misses the box is black; one whose ray passes well inside it is lit
                int checked = 0;
                for (int y = 0; y < n; y += 3) {
                    for (int x = 0; x < n; x += 3) {
                        double[] dir = new double[3];
                        cam.rayDirection(x, y, n, n, dir);
                        double depth = insideDepth(v.grid(), cam.eye(), dir);
                        boolean lit = (img[y * n + x] & 0xFFFFFF) != 0;
                        if (depth <= 0) {
                            assertTrue(!lit, m.label() + ": pixel " + x + "," + y + " outside the box is black");
                            checked++;
                        } else if (depth > 3 && m != RenderMode.SLICER) {
                            assertTrue(lit, m.label() + ": pixel " + x + "," + y + " through the box is lit");
                            checked++;
                        }
                    }
                }
                assertTrue(checked > 300);
            }
        }
    }

    /** World length of the ray inside the grid's box, found by marching the ray in world space (independent of the renderer). */
    private static double insideDepth(Grid g, double[] eye, double[] dir) {
        double len = 0;
        double step = 0.05;
        double[] sp = g.spacing();
        for (double t = 0; t < 400; t += step) {
            double[] p = g.localFromWorld(new double[] {eye[0] + t * dir[0], eye[1] + t * dir[1], eye[2] + t * dir[2]});
            boolean in = true;
            for (int a = 0; a < 3; a++) {
                double u = (p[a] - g.origin()[a]) / sp[a];
                in &= u >= 0 && u <= g.dims()[a] - 1;
            }
            len += in ? step : 0;
        }
        return len;
    }
}
