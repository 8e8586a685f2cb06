package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.TestData;
import volvis.io.VolumeIO;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.DataType;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * The production renderer against {@link ReferenceRenderer}, in every mode, at random views, shaded and
 * not, nearest and trilinear, with and without jitter, on volumes with real gradients (a smooth ball on an
 * anisotropic grid, a quadratic field, a crop of the CT head). Tolerances, in 8-bit levels between the
 * production pixel and 255 times the reference's unquantised colour (docs/RELIABILITY.md, "Reference
 * renderer"):
 * <ul>
 *   <li>slicer, MIP, MinIP and the average: 1 level. Rounding to 8 bits alone gives 0.5; float sample positions (about
 *       1e-5 voxel off the double ones) and float interpolation add far less than a level.</li>
 *   <li>compositing and the 2D transfer function: 1.5 levels. Also the 4096-entry colour and opacity
 *       table (a value rounded by up to 1/8190 of the table's range), the quantised gradient (16 bits per
 *       component against the largest: direction errors near 2^-15), the lobe's 1024-entry table (within
 *       0.001 for n = 10), the 2D opacity-correction table (4096 steps, linear between them) and float
 *       sums. Measured worst so far: 0.62 levels.</li>
 *   <li>at most {@link #OUTLIER_FRACTION} of the pixels beyond that: a float sample position that falls
 *       on the other side of a voxel's half-way plane than the double one picks the neighbouring voxel
 *       under nearest interpolation, a real difference of tiny probability (about 1e-5 per sample and axis);</li>
 *   <li>and a mean difference under {@link #MEAN_TOLERANCE}: 8-bit rounding alone averages 0.25 on lit pixels.</li>
 * </ul>
 * The five bugs these tests were checked against (each put in by hand, seen to fail here, taken out) change
 * pixels by far more: the 2D mode without its opacity correction, a lobe that ignores the shininess,
 * one-sided lighting, swapped y/z weights in the gradient interpolation (the last three with shading on);
 * see docs/RELIABILITY.md.
 */
class ReferenceRendererTest {
    static final int SIZE = 28;
    static final double MEAN_TOLERANCE = 0.3;
    static final double OUTLIER_FRACTION = 0.005;

    /** A smooth ball (a logistic step at radius 7) on an anisotropic grid with an offset origin. */
    static Volume sphere() {
        int nx = 22;
        int ny = 24;
        int nz = 19;
        double[] s = {1, 0.9, 1.2};
        float[] v = new float[nx * ny * nz];
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    double x = (i - 10.3) * s[0];
                    double y = (j - 12.1) * s[1];
                    double z = (k - 9.4) * s[2];
                    double r = Math.sqrt(x * x + y * y + z * z);
                    v[i + nx * (j + ny * k)] = (float) (200 / (1 + Math.exp((r - 7) / 1.3)));
                }
            }
        }
        return new Volume("sphere", DataType.FLOAT, new int[] {nx, ny, nz}, s, new double[] {-3, 5, 1.5}, v);
    }

    /** f = a x² + b y² + c z² with unequal coefficients: a gradient that varies along each axis differently. */
    static Volume quadratic() {
        int n = 20;
        float[] v = new float[n * n * n];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    double x = i - 8.5;
                    double y = j - 10.2;
                    double z = k - 9.0;
                    v[i + n * (j + n * k)] = (float) (0.9 * x * x + 0.4 * y * y + 1.6 * z * z);
                }
            }
        }
        return new Volume("quadratic", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    /** A 30 x 28 x 26 crop of the CT head, with its own spacing. */
    static Volume headCrop() throws IOException {
        Volume h = VolumeIO.read(TestData.dataset("fld/headsq-ct.fld"));
        int cx = 30;
        int cy = 28;
        int cz = 26;
        int i0 = (h.nx() - cx) / 2;
        int j0 = (h.ny() - cy) / 2 + 4;
        int k0 = (h.nz() - cz) / 2;
        float[] v = new float[cx * cy * cz];
        for (int k = 0; k < cz; k++) {
            for (int j = 0; j < cy; j++) {
                for (int i = 0; i < cx; i++) {
                    v[i + cx * (j + cy * k)] = h.voxel(i0 + i, j0 + j, k0 + k);
                }
            }
        }
        return new Volume("headsq crop", h.type(), new int[] {cx, cy, cz}, h.spacing(), new double[] {0, 0, 0}, v);
    }

    /** Transparent over the lower 30 % of the range, then a colour ramp to a fairly opaque top. */
    static TransferFunction transferFunction(Volume v) {
        double lo = v.min();
        double r = v.max() - lo;
        return new TransferFunction(List.of(new ControlPoint(lo, new TFColor(0, 0, 0, 0)),
                new ControlPoint(lo + 0.3 * r, new TFColor(0.7, 0.3, 0.2, 0)),
                new ControlPoint(lo + 0.6 * r, new TFColor(0.9, 0.7, 0.4, 0.25)),
                new ControlPoint(lo + r, new TFColor(1, 1, 0.9, 0.7))));
    }

    /** Two of Levoy's widgets, on the middle and upper range. */
    static List<TriangleWidget> widgets(Volume v, GradientVolume g) {
        double lo = v.min();
        double r = v.max() - lo;
        double m = g.maxMagnitude();
        return List.of(new TriangleWidget(lo + 0.45 * r, 0.4 * r / m, 0.6, 1, 0.6, 0.3),
                new TriangleWidget(lo + 0.8 * r, 0.25 * r / m, 0.8, 0.3, 0.6, 1));
    }

    record Config(RenderMode mode, Interpolation interpolation, boolean shading, double jitter, boolean colour) {
    }

    static List<Config> configs() {
        List<Config> out = new ArrayList<>();
        for (Interpolation in : Interpolation.values()) {
            out.add(new Config(RenderMode.SLICER, in, false, 0, false));
            out.add(new Config(RenderMode.SLICER, in, false, 0, true));
            for (double j : new double[] {0, 1}) {
                out.add(new Config(RenderMode.MIP, in, false, j, j > 0));
                out.add(new Config(RenderMode.MINIP, in, false, j, j > 0));
                out.add(new Config(RenderMode.AVERAGE, in, false, j, j > 0));
                for (boolean sh : new boolean[] {false, true}) {
                    out.add(new Config(RenderMode.COMPOSITE, in, sh, j, false));
                    out.add(new Config(RenderMode.TF2D, in, sh, j, false));
                }
            }
        }
        return out;
    }

    static double tolerance(RenderMode m) {
        // one value per ray through a map, or sums of classified samples (see the class comment)
        return m.usesColourMap() ? 1.0 : 1.5;
    }

    /** Renders {@code v} both ways in every configuration at two random views and checks the tolerances. */
    static void compare(Volume v, String what, long seed) {
        compare(v, what, seed, configs());
    }

    /** As {@link #compare(Volume, String, long)} in the given configurations. */
    static void compare(Volume v, String what, long seed, List<Config> configs) {
        GradientVolume g = GradientVolume.of(v);
        TransferFunction tf = transferFunction(v);
        List<TriangleWidget> ws = widgets(v, g);
        Scene scene = new Scene(v, g, tf, new TransferFunction2D(ws));
        ReferenceRenderer ref = new ReferenceRenderer(v);
        Random rnd = new Random(seed);
        // the cubic filters draw their steps apart, so the other filters keep the views and steps they always had
        Random cubicRnd = new Random(seed + 1000);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (int view = 0; view < 2; view++) {
                double az = 360 * rnd.nextDouble();
                double el = -60 + 120 * rnd.nextDouble();
                for (Config c : configs) {
                    RenderSettings s = RenderSettings.builder().mode(c.mode()).interpolation(c.interpolation())
                            .shading(c.shading()).jitter(c.jitter()).colourMap(c.colour() ? ColourMap.TRANSFER_FUNCTION : ColourMap.GREY)
                            .step(0.4 + 0.3 * (c.interpolation().kernel() != null ? cubicRnd : rnd).nextDouble()).build();
                    String label = what + " " + c + String.format(" az %.1f el %.1f step %.3f", az, el, s.step());
                    int[] px = r.render(scene, Camera.resetFor(v, az, el, 1), SIZE, SIZE, s).argb();
                    double[][] expected = ref.render(tf, ws, az, el, SIZE, s);
                    double tol = tolerance(c.mode());
                    int outliers = 0;
                    double sum = 0;
                    double worst = 0;
                    int lit = 0;
                    for (int i = 0; i < px.length; i++) {
                        int[] got = {Pixels.red(px[i]), Pixels.green(px[i]), Pixels.blue(px[i])};
                        double d = 0;
                        for (int ch = 0; ch < 3; ch++) {
                            double e = 255 * Math.max(0, Math.min(1, expected[i][ch]));
                            d = Math.max(d, Math.abs(got[ch] - e));
                            lit += e > 2 ? 1 : 0;
                        }
                        sum += d;
                        worst = Math.max(worst, d);
                        if (d > tol) {
                            outliers++;
                        }
                    }
                    double mean = sum / px.length;
                    if (System.getenv("VOLVIS_REFERENCE_PRINT") != null) {
                        System.out.printf("%s worst %.2f mean %.3f outliers %d%n", label, worst, mean, outliers);
                    }
                    assertTrue(lit > px.length / 10, label + ": the reference shows too little to compare (" + lit + ")");
                    assertTrue(outliers <= OUTLIER_FRACTION * px.length,
                            label + ": " + outliers + " pixels off by more than " + tol + " levels (worst " + worst + ")");
                    assertTrue(mean <= MEAN_TOLERANCE, label + ": mean difference " + mean + " levels");
                }
            }
        }
    }

    @Test
    void theReferenceJitterHashIsTheRenderersDefinition() {
        for (int y = 0; y < 50; y++) {
            for (int x = 0; x < 50; x++) {
                for (long seed : new long[] {0, 1, -7, 123456789}) {
                    assertEquals(RaycastRenderer.jitterFraction(x, y, seed), ReferenceRenderer.jitterHash(x, y, seed));
                }
            }
        }
    }

    @Test
    void everyModeMatchesTheReferenceOnASphere() {
        // the ball's background is its minimum, so MinIP shows it on the hollow ball (the ball's negative)
        compare(sphere(), "sphere", 1, configs().stream().filter(c -> c.mode() != RenderMode.MINIP).toList());
        Volume ball = sphere();
        float[] hollow = ball.values().clone();
        for (int i = 0; i < hollow.length; i++) {
            hollow[i] = 200 - hollow[i];
        }
        compare(new Volume("hollow sphere", ball.type(), ball.grid(), hollow), "hollow sphere", 4,
                configs().stream().filter(c -> c.mode() == RenderMode.MINIP).toList());
    }

    @Test
    void everyModeMatchesTheReferenceOnAQuadraticField() {
        compare(quadratic(), "quadratic", 2);
    }

    @Test
    void everyModeMatchesTheReferenceOnACropOfTheCtHead() throws IOException {
        compare(headCrop(), "headsq", 3);
    }
}
