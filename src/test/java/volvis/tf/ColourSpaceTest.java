package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The colour spaces of ParaView's presets, against values that follow from their definitions or that ParaView ships. */
class ColourSpaceTest {
    private static final TFColor BLACK = new TFColor(0, 0, 0, 0);
    private static final TFColor WHITE = new TFColor(1, 1, 1, 1);
    private static final TFColor RED = new TFColor(1, 0, 0, 0.2);
    private static final TFColor GREEN = new TFColor(0, 1, 0, 0.4);
    private static final TFColor BLUE = new TFColor(0, 0, 1, 0.6);

    private static void assertRgb(double r, double g, double b, TFColor c, double tol, String what) {
        assertArrayEquals(new double[] {r, g, b}, new double[] {c.r(), c.g(), c.b()}, tol, what + ": " + c);
    }

    @Test
    void rgbIsComponentWiseAndTheOpacityIsLinearInEverySpace() {
        for (double t : new double[] {0, 0.3, 0.5, 1}) {
            assertEquals(RED.lerp(BLUE, t), ColourSpace.RGB.blend(RED, BLUE, t));
            for (ColourSpace s : ColourSpace.values()) {
                assertEquals(0.2 + t * 0.4, s.blend(RED, BLUE, t).a(), 1e-12, s + " at " + t);
            }
        }
    }

    @Test
    void labBlendsBlackAndWhiteThroughTheGreyOfHalfTheLightness() {
        // L* = 50: Y = (66 / 116)^3 = 0.18419, which sRGB encodes as 1.055 Y^(1 / 2.4) - 0.055 = 0.46633
        double y = Math.pow(66 / 116.0, 3);
        double grey = 1.055 * Math.pow(y, 1 / 2.4) - 0.055;
        assertEquals(0.46633, grey, 1e-5);
        assertRgb(grey, grey, grey, ColourSpace.LAB.blend(BLACK, WHITE, 0.5), 1e-4, "Lab midpoint");
        // RGB's midpoint is 0.5, lighter than half the lightness looks
        assertRgb(0.5, 0.5, 0.5, ColourSpace.RGB.blend(BLACK, WHITE, 0.5), 0, "RGB midpoint");
        // the ends are the ends, and any colour survives the trip to Lab and back
        assertRgb(1, 0, 0, ColourSpace.LAB.blend(RED, BLUE, 0), 1e-9, "t = 0");
        assertRgb(0, 0, 1, ColourSpace.LAB.blend(RED, BLUE, 1), 1e-9, "t = 1");
        Random rnd = new Random(7);
        for (int i = 0; i < 200; i++) {
            TFColor c = new TFColor(rnd.nextDouble(), rnd.nextDouble(), rnd.nextDouble(), 1);
            double[] back = ColourSpace.fromLab(ColourSpace.toLab(c));
            assertArrayEquals(new double[] {c.r(), c.g(), c.b()}, back, 1e-12, c.toString());
        }
        // white is L* 100, a* = b* = 0 (D65)
        assertArrayEquals(new double[] {100, 0, 0}, ColourSpace.toLab(WHITE), 1e-3);
    }

    @Test
    void divergingGivesParaViewsCoolToWarmMiddle() {
        // ParaView's "Cool to Warm" preset (Diverging) ships its ends and its middle: the ends blended by Moreland's
        // rule pass through white of magnitude 88 at the middle, the 0.865003 grey the preset writes there
        TFColor cool = new TFColor(0.231373, 0.298039, 0.752941, 1);
        TFColor warm = new TFColor(0.705882, 0.0156863, 0.14902, 1);
        TFColor middle = ColourSpace.DIVERGING.blend(cool, warm, 0.5);
        assertRgb(0.865003, 0.865003, 0.865003, middle, 2e-3, "the middle");
        // a quarter of the way is half way from cool to that white in Msh (M, s and h linear), with white's hue turned by
        // Moreland's rule: spin = s sqrt(M_white^2 - M^2) / (M sin s), added for hues above -0.3 pi (VTK's threshold)
        TFColor quarter = ColourSpace.DIVERGING.blend(cool, warm, 0.25);
        double[] c = msh(ColourSpace.toLab(cool));
        double[] w = msh(ColourSpace.toLab(warm));
        double white = Math.max(88, Math.max(c[0], w[0]));
        double spin = c[1] * Math.sqrt(white * white - c[0] * c[0]) / (c[0] * Math.sin(c[1]));
        double turned = c[2] > -0.3 * Math.PI ? c[2] + spin : c[2] - spin;
        double[] q = msh(ColourSpace.toLab(quarter));
        assertArrayEquals(new double[] {(c[0] + white) / 2, c[1] / 2, (c[2] + turned) / 2}, q, 1e-6, "Msh a quarter of the way");
        assertTrue(quarter.b() > quarter.r() && quarter.r() > cool.r(), "a light blue: " + quarter);
        TFColor three = ColourSpace.DIVERGING.blend(cool, warm, 0.75);
        assertTrue(three.r() > three.b() && three.g() > warm.g(), "a light red: " + three);
        // two colours of near hues do not pass through white: the Lab-like blend of two blues stays blue
        TFColor dark = new TFColor(0.1, 0.1, 0.5, 1);
        TFColor light = new TFColor(0.4, 0.5, 0.9, 1);
        TFColor mid = ColourSpace.DIVERGING.blend(dark, light, 0.5);
        assertTrue(mid.b() > mid.r() + 0.2, "still blue: " + mid);
    }

    /** The sRGB colour of Moreland's Msh (m, s, h). */
    private static TFColor ofMsh(double m, double s, double h) {
        double[] c = ColourSpace.fromLab(new double[] {m * Math.cos(s), m * Math.sin(s) * Math.cos(h), m * Math.sin(s) * Math.sin(h)});
        return new TFColor(c[0], c[1], c[2], 1);
    }

    @Test
    void divergingUsesVtksThresholdsNotThePapers() {
        // two saturated colours 59.7 degrees apart: over VTK's 0.33 pi (59.4), under the paper's pi / 3 (60): through white
        TFColor a = ofMsh(50, 0.6, 0.3);
        TFColor b = ofMsh(50, 0.6, 0.3 + Math.toRadians(59.7));
        double[] pa = msh(ColourSpace.toLab(a));
        double[] pb = msh(ColourSpace.toLab(b));
        double apart = Math.toDegrees(pb[2] - pa[2]);
        assertTrue(apart > 59.4 && apart < 60 && pa[1] > 0.05 && pb[1] > 0.05, "in sRGB's gamut as made: " + apart);
        double[] middle = msh(ColourSpace.toLab(ColourSpace.DIVERGING.blend(a, b, 0.5)));
        assertEquals(88, middle[0], 1e-6, "white of magnitude 88");
        assertEquals(0, middle[1], 1e-6, "unsaturated");
        // a saturated hue of -1.0 rad, between the paper's -pi / 3 (-1.047) and VTK's -0.3 pi (-0.942), with a brighter grey:
        // VTK turns the grey's hue the other way from the saturated one's, h - spin
        TFColor sat = ofMsh(50, 0.6, -1.0);
        TFColor grey = ofMsh(70, 0, 0);
        double[] p = msh(ColourSpace.toLab(sat));
        double[] g = msh(ColourSpace.toLab(grey));
        assertTrue(p[2] > -Math.PI / 3 && p[2] <= -0.3 * Math.PI && g[1] < 0.05, "between the thresholds as made: " + p[2]);
        double spin = p[1] * Math.sqrt(g[0] * g[0] - p[0] * p[0]) / (p[0] * Math.sin(p[1]));
        double[] q = msh(ColourSpace.toLab(ColourSpace.DIVERGING.blend(sat, grey, 0.5)));
        assertArrayEquals(new double[] {(p[0] + g[0]) / 2, p[1] / 2, p[2] - spin / 2}, q, 1e-6, "half way, the hue turned by -spin / 2");
    }

    /** Moreland's Msh of a CIELAB colour: its magnitude, its angle from the L axis, its hue. */
    private static double[] msh(double[] lab) {
        double m = Math.sqrt(lab[0] * lab[0] + lab[1] * lab[1] + lab[2] * lab[2]);
        return new double[] {m, Math.acos(lab[0] / m), Math.atan2(lab[2], lab[1])};
    }

    @Test
    void divergingTurnsAnUnsaturatedEndsHueEitherWayAndNotForADarkerOne() {
        // a saturated hue of 1.0 rad (above -0.3 pi) first, a brighter grey second: the grey's hue is 1.0 + spin
        TFColor sat = ofMsh(50, 0.6, 1.0);
        TFColor grey = ofMsh(70, 0, 0);
        double[] p = msh(ColourSpace.toLab(sat));
        double[] g = msh(ColourSpace.toLab(grey));
        double spin = p[1] * Math.sqrt(g[0] * g[0] - p[0] * p[0]) / (p[0] * Math.sin(p[1]));
        double[] q = msh(ColourSpace.toLab(ColourSpace.DIVERGING.blend(grey, sat, 0.5)));
        assertArrayEquals(new double[] {(p[0] + g[0]) / 2, p[1] / 2, p[2] + spin / 2}, q, 1e-6, "the grey first: its hue turned by +spin");
        // a grey darker than the saturated colour takes its hue unturned
        TFColor dark = ofMsh(30, 0, 0);
        double[] d = msh(ColourSpace.toLab(dark));
        double[] r = msh(ColourSpace.toLab(ColourSpace.DIVERGING.blend(sat, dark, 0.5)));
        assertArrayEquals(new double[] {(p[0] + d[0]) / 2, p[1] / 2, p[2]}, r, 1e-6, "darker: the saturated hue");
        // black (M = 0) blends without NaN
        TFColor black = new TFColor(0, 0, 0, 1);
        TFColor toRed = ColourSpace.DIVERGING.blend(black, RED.withAlpha(1), 0.5);
        assertTrue(toRed.r() > toRed.g() && toRed.r() > 0.1, "black to red: a dark red, " + toRed);
    }

    @Test
    void hsvOfOtherColoursThanThePrimaries() {
        // orange: hue 30 degrees; a steel blue (0.2, 0.4, 0.6): hue 210, saturation 2/3, value 0.6; magenta-ish (0.6, 0.2, 0.4): 330
        assertArrayEquals(new double[] {30 / 360.0, 1, 1}, ColourSpace.toHsv(1, 0.5, 0), 1e-12);
        assertArrayEquals(new double[] {210 / 360.0, 2 / 3.0, 0.6}, ColourSpace.toHsv(0.2, 0.4, 0.6), 1e-12);
        assertArrayEquals(new double[] {330 / 360.0, 2 / 3.0, 0.6}, ColourSpace.toHsv(0.6, 0.2, 0.4), 1e-12);
        assertArrayEquals(new double[] {90 / 360.0, 2 / 3.0, 0.6}, ColourSpace.toHsv(0.4, 0.6, 0.2), 1e-12);
        Random rnd = new Random(11);
        for (int i = 0; i < 200; i++) {
            double[] c = {rnd.nextDouble(), rnd.nextDouble(), rnd.nextDouble()};
            double[] h = ColourSpace.toHsv(c[0], c[1], c[2]);
            assertArrayEquals(c, ColourSpace.fromHsv(h[0], h[1], h[2]), 1e-12, java.util.Arrays.toString(c));
        }
        // across red the other way: 350 degrees to 10 degrees passes through 0, not through cyan
        TFColor rose = new TFColor(1, 0, 1 / 6.0, 0);
        TFColor flame = new TFColor(1, 1 / 6.0, 0, 0);
        assertRgb(1, 0, 0, ColourSpace.HSV.blend(rose, flame, 0.5), 1e-12, "350 to 10");
        assertRgb(1, 0, 0, ColourSpace.HSV.blend(flame, rose, 0.5), 1e-12, "10 to 350");
        assertRgb(1, 0, 1, ColourSpace.HSV.blend(BLUE, RED, 0.5), 1e-12, "blue to red: magenta");
        // a quarter of the way, which tells the wrap's direction: red to blue at 330 degrees, blue to red at 270
        assertRgb(1, 0, 0.5, ColourSpace.HSV.blend(RED, BLUE, 0.25), 1e-12, "red to blue, a quarter");
        assertRgb(0.5, 0, 1, ColourSpace.HSV.blend(BLUE, RED, 0.25), 1e-12, "blue to red, a quarter");
    }

    @Test
    void hsvTakesTheShorterWayRoundTheHues() {
        // red (0 degrees) to blue (240): the shorter way is through magenta (300), not green (120)
        assertRgb(1, 0, 1, ColourSpace.HSV.blend(RED, BLUE, 0.5), 1e-12, "red to blue");
        assertRgb(1, 1, 0, ColourSpace.HSV.blend(RED, GREEN, 0.5), 1e-12, "red to green: yellow");
        assertRgb(0, 1, 1, ColourSpace.HSV.blend(GREEN, BLUE, 0.5), 1e-12, "green to blue: cyan");
        // a grey keeps its value: white to black through 0.5
        assertRgb(0.5, 0.5, 0.5, ColourSpace.HSV.blend(WHITE, BLACK, 0.5), 1e-12, "white to black");
    }

    @Test
    void stepGivesAnIntervalTheColourOfItsSecondPointAsVtkDoes() {
        assertRgb(1, 0, 0, ColourSpace.STEP.blend(RED, BLUE, 0), 0, "at the first point, its own");
        assertRgb(0, 0, 1, ColourSpace.STEP.blend(RED, BLUE, 0.001), 0, "just after it, the second's");
        assertRgb(0, 0, 1, ColourSpace.STEP.blend(RED, BLUE, 0.999), 0, "up to the second point");
        assertEquals(0.2 + 0.5 * 0.4, ColourSpace.STEP.blend(RED, BLUE, 0.5).a(), 1e-12, "the opacity still linear");
    }

    @Test
    void paraViewsNamesAreRead() {
        assertEquals(ColourSpace.DIVERGING, ColourSpace.ofParaViewName("Diverging"));
        assertEquals(ColourSpace.LAB, ColourSpace.ofParaViewName("lab"));
        assertEquals(ColourSpace.LAB, ColourSpace.ofParaViewName("Lab/CIEDE2000"));
        assertEquals(ColourSpace.LAB, ColourSpace.ofParaViewName("Prolab"));
        assertEquals(ColourSpace.HSV, ColourSpace.ofParaViewName(" HSV "));
        assertEquals(ColourSpace.STEP, ColourSpace.ofParaViewName("Step"));
        assertEquals(ColourSpace.RGB, ColourSpace.ofParaViewName("RGB"));
        assertNull(ColourSpace.ofParaViewName("CMYK"));
    }

    @Test
    void aPointAddedInsideADivergingSegmentKeepsItsWhiteCentre() {
        TFColor cool = new TFColor(0.231373, 0.298039, 0.752941, 0);
        TFColor warm = new TFColor(0.705882, 0.0156863, 0.14902, 1);
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, cool), new ControlPoint(1000, warm)), "cw",
                ColourSpace.DIVERGING);
        TFColor at250 = tf.evaluate(250);
        int i = tf.add(new ControlPoint(250, at250.withAlpha(0.5)));
        assertEquals(1, i, "the index of the point added");
        assertEquals(List.of(0.0, 250.0, 500.0, 1000.0), tf.points().stream().map(ControlPoint::value).toList());
        assertEquals(ColourSpace.DIVERGING.blend(cool, warm, 0.5), tf.point(2).color(), "white, at the opacity half way");
        for (int v = 500; v <= 1000; v += 50) {
            TFColor want = ColourSpace.DIVERGING.blend(cool, warm, v / 1000.0);
            TFColor got = tf.evaluate(v);
            assertArrayEquals(new double[] {want.r(), want.g(), want.b(), want.a()}, new double[] {got.r(), got.g(), got.b(), got.a()},
                    1e-12, "the other half as it was, at " + v);
        }
        // one added at the middle, or in a segment that does not pass through white, brings nothing
        TransferFunction again = new TransferFunction(List.of(new ControlPoint(0, cool), new ControlPoint(1000, warm)), "cw",
                ColourSpace.DIVERGING);
        again.add(new ControlPoint(500, again.evaluate(500)));
        assertEquals(3, again.size());
        again.add(new ControlPoint(800, again.evaluate(800)));
        assertEquals(4, again.size(), "white to warm does not pass through white");
        TransferFunction lab = new TransferFunction(List.of(new ControlPoint(0, cool), new ControlPoint(1000, warm)), "cw", ColourSpace.LAB);
        lab.add(new ControlPoint(250, lab.evaluate(250)));
        assertEquals(3, lab.size(), "only Diverging keeps a middle");
    }

    @Test
    void theFunctionItsTableAndItsHistoryFollowTheColourSpace() {
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, BLACK), new ControlPoint(100, WHITE)), "grey",
                ColourSpace.LAB);
        TFColor half = ColourSpace.LAB.blend(BLACK, WHITE, 0.5);
        assertEquals(half, tf.evaluate(50));
        TransferFunction.Table t = tf.table();
        int at = t.index(50f);
        double v = t.lo + at / t.scale;
        TFColor there = ColourSpace.LAB.blend(BLACK, WHITE, v / 100);
        assertEquals(there.r(), t.r[at], 1e-6, "the renderer's table blends in Lab");
        assertEquals(ColourSpace.LAB, tf.unnamedCopy().colourSpace());
        assertEquals(tf.points(), tf.unnamedCopy().points());
        // a preset in another space is one step to undo, the space with the points
        tf.setPoints(List.of(new ControlPoint(0, RED), new ControlPoint(100, BLUE)), "hsv", ColourSpace.HSV);
        assertRgb(1, 0, 1, tf.evaluate(50), 1e-12, "HSV now");
        tf.history().undo();
        assertEquals(ColourSpace.LAB, tf.colourSpace());
        assertEquals(half, tf.evaluate(50));
        // choosing another space is an edit: the name goes, listeners hear it; choosing the same one changes nothing
        java.util.concurrent.atomic.AtomicInteger heard = new java.util.concurrent.atomic.AtomicInteger();
        tf.addListener(f -> heard.incrementAndGet());
        tf.setPoints(tf.points(), "named", ColourSpace.LAB);
        heard.set(0);
        tf.setColourSpace(ColourSpace.LAB);
        assertEquals("named", tf.name());
        assertEquals(0, heard.get());
        tf.setColourSpace(ColourSpace.RGB);
        assertNull(tf.name());
        assertEquals(1, heard.get());
        assertEquals(BLACK.lerp(WHITE, 0.5), tf.evaluate(50));
        tf.setColourSpace(ColourSpace.LAB);
        // an edit of the points keeps the space
        tf.setPoints(List.of(new ControlPoint(0, BLACK), new ControlPoint(50, WHITE)));
        assertEquals(ColourSpace.LAB, tf.colourSpace());
    }
}
