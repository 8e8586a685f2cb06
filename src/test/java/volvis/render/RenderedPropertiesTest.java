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
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/**
 * Properties of rendered images, checked through {@link RaycastRenderer#render} (what the command line
 * and the window run), each of which a plausible bug breaks: the 2D mode's opacity correction, two-sided
 * lighting at oblique normals, and the bilinear fill of interactive frames.
 */
class RenderedPropertiesTest {
    /** A smooth ball, value 200 inside falling to 0 around radius 9, or its negative. */
    private static Volume ball(boolean negated) {
        int n = 26;
        float[] v = new float[n * n * n];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    double r = Math.sqrt((i - 12.3) * (i - 12.3) + (j - 12.6) * (j - 12.6) + (k - 12.1) * (k - 12.1));
                    float f = (float) (200 / (1 + Math.exp((r - 9) / 1.2)));
                    v[i + n * (j + n * k)] = negated ? -f : f;
                }
            }
        }
        return new Volume(negated ? "hole" : "ball", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1},
                new double[] {0, 0, 0}, v);
    }

    private static double meanAbsDifference(int[] a, int[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            s += Math.abs(Pixels.red(a[i]) - Pixels.red(b[i])) + Math.abs(Pixels.green(a[i]) - Pixels.green(b[i]))
                    + Math.abs(Pixels.blue(a[i]) - Pixels.blue(b[i]));
        }
        return s / (3.0 * a.length);
    }

    private static double meanBrightness(int[] a) {
        double s = 0;
        for (int p : a) {
            s += Pixels.red(p) + Pixels.green(p) + Pixels.blue(p);
        }
        return s / (3.0 * a.length);
    }

    @Test
    void the2DModesOpacityIsPerWorldUnitWhateverTheStep() {
        // opacity corrected for the step (DESIGN.md): halving the step four times leaves the image nearly as it was
        Volume v = ball(false);
        GradientVolume g = GradientVolume.of(v);
        TransferFunction2D t2 = new TransferFunction2D(List.of(new TriangleWidget(100, 80.0 / g.maxMagnitude(), 0.3, 1, 0.8, 0.5)));
        Scene scene = new Scene(v, g, TransferFunction.greyRamp(0, 200), t2);
        Camera cam = Camera.resetFor(v, 25, 15, 1);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            RenderSettings s = RenderSettings.builder().mode(RenderMode.TF2D).earlyTermination(1.0).build();
            int[] coarse = r.render(scene, cam, 40, 40, s.toBuilder().step(0.8).build()).argb();
            int[] fine = r.render(scene, cam, 40, 40, s.toBuilder().step(0.1).build()).argb();
            double b = meanBrightness(fine);
            assertTrue(b > 20, "the shell shows: " + b);
            // sampling a shell at 0.8 or 0.1 voxels differs by discretisation only: a few levels on average
            assertTrue(meanAbsDifference(coarse, fine) < 0.05 * b,
                    "step 0.8 vs 0.1: mean difference " + meanAbsDifference(coarse, fine) + " of brightness " + b);
        }
    }

    @Test
    void aBallAndAHoleOfTheSameShapeAreLitAlikeFromEverySide() {
        // the hole's gradient points outwards where the ball's points inwards: two-sided lighting makes
        // their shaded images the same, one-sided lighting leaves one of them at the ambient term
        Volume ball = ball(false);
        Volume hole = ball(true);
        TransferFunction tfBall = new TransferFunction(List.of(new ControlPoint(0, new TFColor(0.9, 0.8, 0.6, 0)),
                new ControlPoint(60, new TFColor(0.9, 0.8, 0.6, 0)), new ControlPoint(140, new TFColor(0.9, 0.8, 0.6, 0.9)),
                new ControlPoint(200, new TFColor(0.9, 0.8, 0.6, 0.9))));
        TransferFunction tfHole = new TransferFunction(List.of(new ControlPoint(-200, new TFColor(0.9, 0.8, 0.6, 0.9)),
                new ControlPoint(-140, new TFColor(0.9, 0.8, 0.6, 0.9)), new ControlPoint(-60, new TFColor(0.9, 0.8, 0.6, 0)),
                new ControlPoint(0, new TFColor(0.9, 0.8, 0.6, 0))));
        Scene a = RenderTestSupport.scene(ball, tfBall, true);
        Scene b = RenderTestSupport.scene(hole, tfHole, true);
        TransferFunction2D w = new TransferFunction2D(List.of(new TriangleWidget(100, 60.0 / a.gradient().maxMagnitude(), 0.7, 0.9, 0.8, 0.6)));
        TransferFunction2D wNeg = new TransferFunction2D(List.of(new TriangleWidget(-100, 60.0 / b.gradient().maxMagnitude(), 0.7, 0.9, 0.8, 0.6)));
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (RenderMode m : new RenderMode[] {RenderMode.COMPOSITE, RenderMode.TF2D}) {
                Scene sa = m == RenderMode.TF2D ? new Scene(ball, a.gradient(), tfBall, w) : a;
                Scene sb = m == RenderMode.TF2D ? new Scene(hole, b.gradient(), tfHole, wNeg) : b;
                for (double[] view : new double[][] {{0, 0}, {40, 25}, {160, -35}}) {
                    Camera cam = Camera.resetFor(ball, view[0], view[1], 1);
                    RenderSettings s = RenderSettings.builder().mode(m).shading(true).step(0.3).build();
                    int[] ia = r.render(sa, cam, 40, 40, s).argb();
                    int[] ib = r.render(sb, cam, 40, 40, s).argb();
                    double bright = meanBrightness(ia);
                    assertTrue(bright > 5, m.label() + " shows the ball: " + bright);
                    // float table indices and gradient rounding are not exactly symmetric: a level or so
                    assertTrue(meanAbsDifference(ia, ib) < 1.0, m.label() + " at " + view[0] + ", " + view[1]
                            + ": ball and hole differ by " + meanAbsDifference(ia, ib) + " levels on average");
                }
            }
        }
    }

    @Test
    void interactiveFramesFillBetweenTracedPixelsBilinearly() {
        Volume head = Phantoms.sheppLoganHead(48);
        Scene scene = RenderTestSupport.scene(head, TransferFunction.defaultFor(head), false);
        int w = 71;
        int h = 64;
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            Camera cam = Camera.resetFor(head, 20, 10, (double) w / h);
            for (RenderMode m : new RenderMode[] {RenderMode.MIP, RenderMode.COMPOSITE}) {
                RenderSettings s = RenderSettings.builder().mode(m).build();
                for (int k : new int[] {2, 3, 4}) {
                    RenderResult full = r.render(scene, cam, w, h, s);
                    RenderResult fast = r.render(scene, cam, w, h, s.toBuilder().interactive(true).jump(k).build());
                    int lastX = (w - 1) / k * k;
                    int lastY = (h - 1) / k * k;
                    int between = 0;
                    for (int y = 0; y < lastY; y++) {
                        for (int x = 0; x < lastX; x++) {
                            int xa = x / k * k;
                            int ya = y / k * k;
                            double fx = (x - xa) / (double) k;
                            double fy = (y - ya) / (double) k;
                            for (int shift : new int[] {16, 8, 0}) {
                                double c00 = full.pixel(xa, ya) >> shift & 0xFF;
                                double c10 = full.pixel(xa + k, ya) >> shift & 0xFF;
                                double c01 = full.pixel(xa, ya + k) >> shift & 0xFF;
                                double c11 = full.pixel(xa + k, ya + k) >> shift & 0xFF;
                                double expected = (1 - fy) * ((1 - fx) * c00 + fx * c10) + fy * ((1 - fx) * c01 + fx * c11);
                                int got = fast.pixel(x, y) >> shift & 0xFF;
                                assertEquals(expected, got, 0.5 + 1e-3, m.label() + " k = " + k + " pixel " + x + ", " + y);
                                if (Math.abs(expected - c00) > 1 && Math.abs(expected - c11) > 1) {
                                    between++;
                                }
                            }
                        }
                    }
                    assertTrue(between > 100, "enough pixels lie strictly between their corners to tell blends from copies: " + between);
                    // the last traced row and column blend along themselves; beyond them the last traced
                    // pixels are held (71 x 64 puts the last traced row or column on the border for some k)
                    for (int y = 0; y < h; y++) {
                        for (int x = 0; x < w; x++) {
                            if (x < lastX && y < lastY) {
                                continue;
                            }
                            int xa = Math.min(x / k * k, lastX);
                            int xb = Math.min(xa + k, lastX);
                            int ya = Math.min(y / k * k, lastY);
                            int yb = Math.min(ya + k, lastY);
                            double fx = xb > xa ? (x - xa) / (double) k : 0;
                            double fy = yb > ya ? (y - ya) / (double) k : 0;
                            for (int shift : new int[] {16, 8, 0}) {
                                double c00 = full.pixel(xa, ya) >> shift & 0xFF;
                                double c10 = full.pixel(xb, ya) >> shift & 0xFF;
                                double c01 = full.pixel(xa, yb) >> shift & 0xFF;
                                double c11 = full.pixel(xb, yb) >> shift & 0xFF;
                                double expected = (1 - fy) * ((1 - fx) * c00 + fx * c10) + fy * ((1 - fx) * c01 + fx * c11);
                                int got = fast.pixel(x, y) >> shift & 0xFF;
                                assertEquals(expected, got, 0.5 + 1e-3, m.label() + " k = " + k + " border pixel " + x + ", " + y);
                            }
                        }
                    }
                }
            }
        }
    }
}
