package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * Editing a transfer function as the editors do (add, move, remove, replace, steps of two points at one
 * value), the lookup table the renderer reads, the opacity unit's edges, the built-in presets and the 2D
 * function's editing and classification outside every widget.
 */
class TransferFunctionEditingTest {
    private static final TFColor BLACK = new TFColor(0, 0, 0, 0);
    private static final TFColor RED = new TFColor(1, 0, 0, 0.5);
    private static final TFColor GREEN = new TFColor(0, 1, 0, 0.25);
    private static final TFColor WHITE = new TFColor(1, 1, 1, 1);

    private static ControlPoint p(double v, TFColor c) {
        return new ControlPoint(v, c);
    }

    @Test
    void pointsGivenOutOfOrderAreSortedAndSetPointsReplacesThemAll() {
        TransferFunction tf = new TransferFunction(List.of(p(20, WHITE), p(0, BLACK), p(10, RED)));
        assertEquals(List.of(p(0, BLACK), p(10, RED), p(20, WHITE)), tf.points());
        assertEquals(0.75, tf.evaluate(15).a(), 1e-12, "half-way from red (0.5) to white (1)");

        AtomicInteger heard = new AtomicInteger();
        tf.addListener(f -> heard.incrementAndGet());
        TransferFunction.Table before = tf.table();
        tf.setPoints(List.of(p(5, GREEN), p(-5, WHITE)));
        assertEquals(List.of(p(-5, WHITE), p(5, GREEN)), tf.points(), "the old points are gone");
        assertEquals(1, heard.get(), "listeners hear of the new points");
        TransferFunction.Table after = tf.table();
        assertEquals(-5f, after.lo, 1e-6f, "the table is rebuilt over the new points");
        assertEquals(GREEN.a(), after.a[after.index(5f)], 1e-6);
        assertTrue(before != after);
        assertThrows(IllegalArgumentException.class, () -> tf.setPoints(List.of()));
    }

    @Test
    void aPointAddedAtAnExistingValueGoesAfterItMakingAStepThatIsLeftContinuous() {
        TransferFunction tf = new TransferFunction(List.of(p(0, BLACK), p(10, RED)));
        assertEquals(2, tf.add(p(10, GREEN)), "after the point of the same value");
        assertEquals(3, tf.add(p(20, WHITE)), "at the end");
        assertEquals(0, tf.add(p(-10, BLACK)), "at the start");
        // at the step the function takes the colour of the point before it, just above it the one after
        assertEquals(RED, tf.evaluate(10));
        assertEquals(GREEN.a() + (WHITE.a() - GREEN.a()) * 1e-3, tf.evaluate(10.01).a(), 1e-9);

        // a step at the first point: the first point's colour at it, the second's just above
        TransferFunction s = new TransferFunction(List.of(p(0, RED), p(0, GREEN), p(10, WHITE)));
        assertEquals(RED, s.evaluate(0));
        assertEquals(RED, s.evaluate(-1));
        assertEquals(GREEN.r() + (WHITE.r() - GREEN.r()) * 0.01, s.evaluate(0.1).r(), 1e-9);
    }

    @Test
    void movingAPointKeepsItBetweenItsNeighbours() {
        TransferFunction tf = new TransferFunction(List.of(p(0, BLACK), p(10, RED), p(20, WHITE)));
        tf.set(0, p(15, GREEN));
        assertEquals(p(10, GREEN), tf.point(0), "the first point stops at the second");
        tf.set(0, p(-3, BLACK));
        assertEquals(-3, tf.point(0).value());
        tf.set(1, p(-50, RED));
        assertEquals(-3, tf.point(1).value(), "the middle point stops at the one before");
        tf.set(1, p(50, RED));
        assertEquals(20, tf.point(1).value(), "the middle point stops at the one after");
        tf.set(1, p(7, RED));
        assertEquals(7, tf.point(1).value());
        tf.set(2, p(1, WHITE));
        assertEquals(7, tf.point(2).value(), "the last point stops at the one before");
        tf.set(2, p(40, WHITE));
        assertEquals(40, tf.point(2).value());
    }

    @Test
    void theLastPointCannotBeRemoved() {
        TransferFunction tf = new TransferFunction(List.of(p(3, RED)));
        AtomicInteger heard = new AtomicInteger();
        tf.addListener(f -> heard.incrementAndGet());
        tf.remove(0);
        assertEquals(1, tf.size());
        assertEquals(RED, tf.evaluate(100));
        assertEquals(0, heard.get());
    }

    @Test
    void theTableAgreesWithTheFunctionAndRoundsToTheNearestEntry() {
        List<TransferFunction> tfs = List.of(
                new TransferFunction(List.of(p(-100, BLACK), p(-20, RED), p(60, GREEN), p(300, WHITE))),
                // a step at one value: the table has to span more than a point
                new TransferFunction(List.of(p(5, RED), p(5, WHITE))),
                new TransferFunction(List.of(p(5, GREEN))));
        for (TransferFunction tf : tfs) {
            TransferFunction.Table t = tf.table();
            double lo = tf.point(0).value();
            double hi = Math.max(tf.point(tf.size() - 1).value(), lo + 1);
            for (int k = 1; k < 200; k++) {
                double v = lo + (hi - lo) * k / 200.0;
                int i = t.index((float) v);
                TFColor c = tf.evaluate(v);
                assertEquals(c.a(), t.a[i], 0.01, "alpha at " + v);
                assertEquals(c.r(), t.r[i], 0.01, "red at " + v);
                assertEquals(c.g(), t.g[i], 0.01, "green at " + v);
                assertEquals(c.b(), t.b[i], 0.01, "blue at " + v);
            }
            // nearest entry: 0.4 of an entry rounds down, 0.6 up; beyond the ends the end entries
            assertEquals(100, t.index((float) (t.lo + 100.4 / t.scale)));
            assertEquals(101, t.index((float) (t.lo + 100.6 / t.scale)));
            assertEquals(0, t.index((float) (t.lo - 10 / t.scale)));
            assertEquals(TransferFunction.TABLE_SIZE - 1, t.index((float) (t.lo + (TransferFunction.TABLE_SIZE - 0.4) / t.scale)));
            assertEquals(TransferFunction.TABLE_SIZE - 1, t.index(Float.MAX_VALUE));
        }
    }

    private static Volume volumeWithSpacing(double sx, double sy, double sz) {
        return new Volume("s", DataType.FLOAT, new int[] {2, 2, 2}, new double[] {sx, sy, sz}, new double[] {0, 0, 0},
                new float[] {0, 1, 2, 3, 4, 5, 6, 7});
    }

    @Test
    void theOpacityUnitIsOneWorldUnitForVoxelsFromATenthToTenUnitsInclusive() {
        assertEquals(1, TransferFunction.unitDistance(volumeWithSpacing(0.1, 0.2, 0.3)));
        assertEquals(1, TransferFunction.unitDistance(volumeWithSpacing(10, 20, 30)));
        assertEquals(1, TransferFunction.unitDistance(volumeWithSpacing(2, 1, 3)));
        assertEquals(0.05, TransferFunction.unitDistance(volumeWithSpacing(0.2, 0.05, 0.3)), 1e-15);
        assertEquals(11, TransferFunction.unitDistance(volumeWithSpacing(11, 20, 30)));
    }

    @Test
    void presetsAreStretchedOverTheRangeAsked() {
        assertEquals(List.of("Grey ramp", "Bone", "Hot", "CT soft tissue and bone"), Presets.names());
        TransferFunction bone = Presets.create("Bone", 100, 300);
        assertEquals(5, bone.size());
        assertEquals(100, bone.point(0).value(), 1e-12);
        assertEquals(100 + 0.45 * 200, bone.point(2).value(), 1e-12);
        assertEquals(new TFColor(0.85, 0.7, 0.55, 0.1), bone.point(2).color());
        assertEquals(300, bone.point(4).value(), 1e-12);
        assertEquals(0.25, bone.evaluate(100 + 0.575 * 200).a(), 1e-9, "half-way from 0.1 at 0.45 to 0.4 at 0.7");
        // an empty range is stretched over one unit above lo
        TransferFunction grey = Presets.create("Grey ramp", 7, 7);
        assertEquals(7, grey.point(0).value());
        assertEquals(8, grey.point(1).value());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Presets.create("Nope", 0, 1));
        assertTrue(e.getMessage().contains("Bone"), e.getMessage());
    }

    @Test
    void colourAndWidgetCopiesChangeOnlyWhatTheyName() {
        assertEquals(new TFColor(1, 0, 0, 0.9), RED.withAlpha(0.9));
        assertEquals(new TFColor(0.1, 0.2, 0.3, 0.5), RED.withRgb(0.1, 0.2, 0.3));
        TriangleWidget w = new TriangleWidget(100, 2, 0.5, 1, 0.5, 0.25);
        assertEquals(new TriangleWidget(50, 2, 0.5, 1, 0.5, 0.25), w.withBase(50));
        assertEquals(new TriangleWidget(100, 3, 0.5, 1, 0.5, 0.25), w.withRadius(3));
        assertEquals(new TriangleWidget(100, 2, 0.75, 1, 0.5, 0.25), w.withOpacity(0.75));
        assertEquals(new TriangleWidget(100, 2, 0.5, 0, 0, 1), w.withColor(0, 0, 1));
        assertThrows(IllegalArgumentException.class, () -> w.withRadius(0));
    }

    @Test
    void editingTheTwoDFunctionChangesWhatTheRendererClassifiesAndTellsListeners() {
        TriangleWidget a = new TriangleWidget(100, 2, 0.5, 1, 0, 0);
        TriangleWidget b = new TriangleWidget(200, 2, 0.8, 0, 0, 1);
        TransferFunction2D tf = new TransferFunction2D(List.of(a));
        List<TransferFunction2D> heard = new ArrayList<>();
        tf.addListener(heard::add);
        float[] rgba = new float[4];
        assertEquals(1, tf.add(b), "index of the new widget");
        assertEquals(2, tf.size());
        assertEquals(List.of(a, b), tf.widgets());
        assertEquals(0.8f, tf.pack().classify(200, 0, rgba), 1e-6f);
        tf.set(1, b.withOpacity(0.4));
        assertEquals(0.4f, tf.pack().classify(200, 0, rgba), 1e-6f);
        tf.remove(0);
        assertEquals(0f, tf.pack().classify(100, 0, rgba), "the widget at 100 is gone");
        tf.setWidgets(List.of(a));
        assertEquals(List.of(a), tf.widgets(), "setWidgets replaces the widgets");
        assertEquals(0.5f, tf.pack().classify(100, 0, rgba), 1e-6f);
        assertEquals(4, heard.size(), "one notice per edit");
        assertTrue(heard.stream().allMatch(t -> t == tf));
    }

    @Test
    void aSampleOutsideEveryWidgetIsTransparentBlackNotNaN() {
        TransferFunction2D tf = new TransferFunction2D(List.of(new TriangleWidget(100, 2, 0.5, 1, 1, 1)));
        float[] rgba = {9, 9, 9, 9};
        assertEquals(0f, tf.pack().classify(150, 5, rgba));
        assertEquals(0f, rgba[0]);
        assertEquals(0f, rgba[1]);
        assertEquals(0f, rgba[2]);
        assertEquals(0f, rgba[3]);
        assertFalse(Float.isNaN(rgba[0]));
        float[] none = {9, 9, 9, 9};
        assertEquals(0f, new TransferFunction2D(List.of()).pack().classify(1, 1, none));
        assertEquals(0f, none[0]);
    }
}
