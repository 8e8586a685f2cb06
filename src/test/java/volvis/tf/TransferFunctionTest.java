package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import volvis.volume.Phantoms;

class TransferFunctionTest {
    @Test
    void interpolatesLinearlyBetweenPointsAndClampsOutside() {
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(10, new TFColor(0, 0, 0, 0)),
                new ControlPoint(20, new TFColor(1, 0.5, 0, 1))));
        assertEquals(0.5, tf.evaluate(15).r(), 1e-12);
        assertEquals(0.25, tf.evaluate(15).g(), 1e-12);
        assertEquals(0, tf.evaluate(-100).a());
        assertEquals(1, tf.evaluate(1e6).a());
        TransferFunction.Table t = tf.table();
        assertEquals(0.5, t.a[t.index(15f)], 1e-3);
        assertEquals(0.0, t.a[t.index(5f)]);
        assertEquals(1.0, t.a[t.index(25f)]);
    }

    @Test
    void theTableIsRebuiltAfterAChangeAndListenersHearIt() {
        TransferFunction tf = TransferFunction.greyRamp(0, 100);
        AtomicInteger heard = new AtomicInteger();
        tf.addListener(f -> heard.incrementAndGet());
        TransferFunction.Table before = tf.table();
        assertSame(before, tf.table());
        int i = tf.add(new ControlPoint(50, new TFColor(1, 0, 0, 0.9)));
        assertEquals(1, i);
        assertEquals(1, heard.get());
        TransferFunction.Table after = tf.table();
        assertNotSame(before, after);
        assertEquals(0.9, after.a[after.index(50f)], 1e-3);
        tf.set(1, new ControlPoint(500, new TFColor(1, 0, 0, 0.9)));
        assertEquals(100, tf.point(1).value(), "kept between its neighbours");
        tf.remove(1);
        assertEquals(3, heard.get());
        assertEquals(2, tf.size());
    }

    @Test
    void opacityCorrectionForTheStep() {
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, new TFColor(1, 1, 1, 0.5))));
        float[] a = tf.table().opacityForStep(0.5);
        assertEquals(1 - Math.sqrt(0.5), a[0], 1e-6);
        assertEquals(0.5, tf.table().opacityForStep(1)[7], 1e-6);
    }

    @Test
    void theDefaultShowsSomethingAboveTheBackground() {
        // the Shepp-Logan phantom is a CT phantom: shorts over more than 1000 units with air around it
        var ct = Phantoms.sheppLoganHead(32);
        assertTrue(CtPresets.looksLikeCt(ct));
        assertEquals(CtPresets.create("ct-soft-tissue", ct, CtPresets.TOP_OPACITY).points(), TransferFunction.defaultFor(ct).points());
        // a float field is not: the data-driven ramp, with the top opacity for a quarter of its diagonal (one unit a voxel)
        var v = Phantoms.marschnerLobb(24);
        assertTrue(!CtPresets.looksLikeCt(v));
        TransferFunction tf = TransferFunction.defaultFor(v);
        assertEquals(0, tf.evaluate(v.min()).a());
        double path = 0.25 * Math.sqrt(3) * 23 * v.spacing()[0];
        assertEquals(DefaultTransferFunctions.topOpacity(path), tf.evaluate(v.max()).a(), 1e-6);
        double[] ramp = DefaultTransferFunctions.interestingRange(v.histogram());
        assertTrue(tf.evaluate(v.max()).a() > tf.evaluate(ramp[0] + 0.25 * (ramp[1] - ramp[0])).a(), "opacity rises through the ramp");
    }


    /** Eq. 3 where the renderer evaluates it, {@link TransferFunction2D.Packed#classify}. */
    private static float levoy(double f, double g, double fv, double r, double av) {
        float[] rgba = new float[4];
        return new TransferFunction2D(List.of(new TriangleWidget(fv, r, av, 1, 1, 1))).pack().classify((float) f, (float) g, rgba);
    }

    @Test
    void levoyOpacityAtTheIsovalueAtTheBandEdgeAndOutside() {
        double fv = 100;
        double r = 2;
        double av = 0.8;
        assertEquals(av, levoy(100, 0, fv, r, av), 1e-6, "f = f_v, |∇f| = 0");
        assertEquals(0, levoy(100.01, 0, fv, r, av), 1e-6, "off the isovalue with no gradient");
        assertEquals(av, levoy(100, 7, fv, r, av), 1e-6, "f = f_v with a gradient");
        assertEquals(av * (1 - 5 / (2.0 * 5)), levoy(105, 5, fv, r, av), 1e-6, "inside the band");
        assertEquals(av * (1 - 3 / (2.0 * 5)), levoy(97, 5, fv, r, av), 1e-6, "inside the band, below");
        assertEquals(0, levoy(110, 5, fv, r, av), 1e-6, "at the edge |f_v − f| = r |∇f|");
        assertEquals(0, levoy(111, 5, fv, r, av), 1e-6, "outside");
        assertEquals(0, levoy(89, 5, fv, r, av), 1e-6, "outside, below");
    }

    @Test
    void twoWidgetsCombineAsOneMinusTheProductOfTransparencies() {
        TriangleWidget a = new TriangleWidget(100, 2, 0.5, 1, 0, 0);
        TriangleWidget b = new TriangleWidget(104, 2, 0.6, 0, 0, 1);
        TransferFunction2D tf = new TransferFunction2D(List.of(a, b));
        double f = 102;
        double g = 2;
        // by eq. 3: |f − f_v| = 2 in a band of r |∇f| = 4
        double aa = 0.5 * (1 - 2 / 4.0);
        double ab = 0.6 * (1 - 2 / 4.0);
        float[] rgba = new float[4];
        assertEquals(1 - (1 - aa) * (1 - ab), tf.pack().classify((float) f, (float) g, rgba), 1e-6);
        assertEquals(1 - (1 - aa) * (1 - ab), rgba[3], 1e-6);
        assertEquals(aa / (aa + ab), rgba[0], 1e-6, "colour weighted by each widget's opacity");
        assertEquals(ab / (aa + ab), rgba[2], 1e-6);
    }

    @Test
    void aWidgetOfRadiusZeroIsRefused() {
        IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> new TriangleWidget(100, 0, 0.5, 1, 1, 1));
        assertTrue(e.getMessage().startsWith("radius must be positive"), e.getMessage());
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> new TriangleWidget(100, -1, 0.5, 1, 1, 1));
        org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class, () -> new TriangleWidget(100, Double.NaN, 0.5, 1, 1, 1));
        // the default of a constant volume (no range, no gradient) still makes a valid widget
        float[] c = new float[27];
        java.util.Arrays.fill(c, 42);
        var v = new volvis.volume.Volume("c", volvis.volume.DataType.FLOAT, new int[] {3, 3, 3}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, c);
        TriangleWidget w = TransferFunction2D.defaultFor(volvis.volume.GradientVolume.of(v)).widget(0);
        assertTrue(w.radius() > 0);
    }
}
