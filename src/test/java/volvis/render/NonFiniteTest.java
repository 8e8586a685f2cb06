package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.DataType;
import volvis.volume.GradientVolume;
import volvis.volume.Histogram;
import volvis.volume.Volume;

/** NaN and infinities (masked cells of a simulation) are ignored by the statistics and never reach a pixel. */
class NonFiniteTest {
    private static final int N = 32;

    private static float[] ball() {
        float[] v = new float[N * N * N];
        for (int k = 0; k < N; k++) {
            for (int j = 0; j < N; j++) {
                for (int i = 0; i < N; i++) {
                    double r = Math.sqrt((i - 15.5) * (i - 15.5) + (j - 14) * (j - 14) + (k - 16) * (k - 16)) / 12;
                    // a dark spot below the background, off the bright centre, so that a minimum along the ray shows something too
                    double spot = Math.sqrt((i - 8) * (i - 8) + (j - 14) * (j - 14) + (k - 16) * (k - 16));
                    v[i + N * (j + N * k)] = spot < 2.5 ? 0f : (float) (10 + 240 * Math.max(0, 1 - r * r));
                }
            }
        }
        return v;
    }

    private static Volume withNonFinite() {
        float[] v = ball();
        Random rnd = new Random(3);
        float[] bad = {Float.NaN, Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY};
        for (int n = 0; n < 40; n++) {
            v[rnd.nextInt(v.length)] = bad[n % 3];
        }
        return new Volume("nan", DataType.FLOAT, new int[] {N, N, N}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    @Test
    void statisticsIgnoreNonFiniteValues() {
        Volume clean = new Volume("c", DataType.FLOAT, new int[] {N, N, N}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, ball());
        Volume v = withNonFinite();
        assertEquals(40, v.nonFiniteCount());
        assertEquals(clean.min(), v.min());
        assertTrue(v.max() <= clean.max() && v.max() > 240);
        Histogram h = v.histogram();
        assertEquals(v.voxelCount(), h.total());
        for (float x : v.values()) {
            assertTrue(Float.isFinite(x));
        }
        GradientVolume g = GradientVolume.of(v);
        assertTrue(Float.isFinite(g.maxMagnitude()) && g.maxMagnitude() > 10, "gradient maximum " + g.maxMagnitude());
        Volume allNan = new Volume("n", DataType.FLOAT, new int[] {2, 2, 2}, new double[] {1, 1, 1}, new double[] {0, 0, 0},
                new float[] {Float.NaN, Float.NaN, Float.NaN, Float.NaN, Float.NaN, Float.NaN, Float.NaN, Float.NaN});
        assertEquals(0f, allNan.min());
        assertEquals(0f, allNan.max());
    }

    @Test
    void noModeDrawsAHoleOrANaNColour() {
        Volume clean = new Volume("c", DataType.FLOAT, new int[] {N, N, N}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, ball());
        Volume dirty = withNonFinite();
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)),
                new ControlPoint(50, new TFColor(0.8, 0.5, 0.3, 0.05)), new ControlPoint(250, new TFColor(1, 1, 1, 0.8))));
        TransferFunction2D t2 = new TransferFunction2D(List.of(new TriangleWidget(150, 2.0, 0.7, 1, 0.8, 0.6)));
        Scene a = new Scene(clean, GradientVolume.of(clean), tf, t2);
        Scene b = new Scene(dirty, GradientVolume.of(dirty), tf, t2);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (RenderMode m : RenderMode.values()) {
                for (boolean shading : new boolean[] {false, true}) {
                    RenderSettings s = RenderSettings.builder().mode(m).shading(shading).jitter(0.5).build();
                    Camera cam = Camera.resetFor(clean, 30, 20, 1);
                    int[] ia = r.render(a, cam, 80, 80, s).argb();
                    int[] ib = r.render(b, cam, 80, 80, s).argb();
                    double sa = 0;
                    double sb = 0;
                    for (int i = 0; i < ia.length; i++) {
                        boolean litA = (ia[i] & 0xFFFFFF) != 0;
                        boolean litB = (ib[i] & 0xFFFFFF) != 0;
                        assertTrue(!litA || litB, m.label() + (shading ? " shaded" : "") + ": pixel " + i + " went black");
                        sa += brightness(ia[i]);
                        sb += brightness(ib[i]);
                    }
                    assertTrue(sa > 0 && Math.abs(sa - sb) < 0.1 * sa, m.label() + " brightness " + sa + " vs " + sb);
                }
            }
        }
    }

    @Test
    void gradientMaximumAndBlockBoundsStayFiniteAndSkippingChangesNoPixel() {
        Volume dirty = withNonFinite();
        GradientVolume g = GradientVolume.of(dirty);
        assertTrue(Float.isFinite(g.maxMagnitude()));
        for (float b : g.blockMaxMagnitude()) {
            assertTrue(Float.isFinite(b));
        }
        var bb = dirty.blockBounds();
        for (int b = 0; b < bb.blockCount(); b++) {
            assertTrue(Float.isFinite(bb.lower()[b]) && Float.isFinite(bb.upper()[b]), "block " + b);
        }
        for (int l = 0; l < bb.levels(); l++) {
            for (float u : bb.upper(l)) {
                assertTrue(Float.isFinite(u));
            }
        }
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)),
                new ControlPoint(50, new TFColor(0.8, 0.5, 0.3, 0)), new ControlPoint(250, new TFColor(1, 1, 1, 0.8))));
        Scene scene = new Scene(dirty, g, tf, new TransferFunction2D(List.of(new TriangleWidget(150, 2.0, 0.7, 1, 0.8, 0.6))));
        try (RaycastRenderer skip = new RaycastRenderer(2); RaycastRenderer plain = new RaycastRenderer(2)) {
            plain.setSkipping(false);
            for (RenderMode m : RenderMode.values()) {
                for (boolean shading : new boolean[] {false, true}) {
                    RenderSettings s = RenderSettings.builder().mode(m).shading(shading).jitter(0.5).build();
                    for (double az : new double[] {0, 50, 200}) {
                        Camera cam = Camera.resetFor(dirty, az, 20, 1);
                        org.junit.jupiter.api.Assertions.assertArrayEquals(plain.render(scene, cam, 48, 48, s).argb(),
                                skip.render(scene, cam, 48, 48, s).argb(), m.label() + (shading ? " shaded" : "") + " at " + az);
                    }
                }
            }
        }
    }

    private static int brightness(int argb) {
        return (argb >> 16 & 0xFF) + (argb >> 8 & 0xFF) + (argb & 0xFF);
    }
}
