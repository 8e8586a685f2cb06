package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Undo, redo, grouped edits and unsaved-edit tracking, through the transfer functions that own the histories. */
class EditHistoryTest {
    private static ControlPoint p(double v, double a) {
        return new ControlPoint(v, new TFColor(1, 1, 1, a));
    }

    private static TransferFunction ramp() {
        return new TransferFunction(List.of(p(0, 0), p(100, 1)), "Ramp");
    }

    private static TriangleWidget widget(double base) {
        return new TriangleWidget(base, 2, 0.5, 1, 1, 1);
    }

    @Test
    void eachEditIsOneStepUndoneAndRedoneInOrderWithThePresetsName() {
        TransferFunction tf = ramp();
        List<List<ControlPoint>> states = new ArrayList<>();
        states.add(tf.points());
        tf.add(p(50, 0.5));
        states.add(tf.points());
        tf.set(1, p(60, 0.25));
        states.add(tf.points());
        tf.remove(0);
        states.add(tf.points());
        assertNull(tf.name(), "edited by hand");
        int[] told = {0};
        tf.addListener(f -> told[0]++);
        for (int s = states.size() - 2; s >= 0; s--) {
            assertTrue(tf.history().undo());
            assertEquals(states.get(s), tf.points(), "undone to state " + s);
        }
        assertEquals(3, told[0], "listeners see every undo");
        assertEquals("Ramp", tf.name(), "the preset's name comes back with its points");
        assertFalse(tf.history().canUndo());
        assertFalse(tf.history().undo(), "nothing left to undo");
        for (int s = 1; s < states.size(); s++) {
            assertTrue(tf.history().redo());
            assertEquals(states.get(s), tf.points(), "redone to state " + s);
        }
        assertFalse(tf.history().canRedo());
        assertFalse(tf.history().redo(), "nothing left to redo");
        // undoing and redoing made no step of its own: the same three steps are there to undo
        for (int s = 0; s < 3; s++) {
            assertTrue(tf.history().undo());
        }
        assertFalse(tf.history().canUndo());
    }

    @Test
    void aNewEditAfterAnUndoDropsWhatCouldBeRedone() {
        TransferFunction tf = ramp();
        tf.add(p(50, 0.5));
        tf.history().undo();
        assertTrue(tf.history().canRedo());
        tf.add(p(20, 0.1));
        assertFalse(tf.history().canRedo());
        assertTrue(tf.history().undo());
        assertEquals(ramp().points(), tf.points());
    }

    @Test
    void aChangeToTheSameStateIsNoStep() {
        // its own points given back (this emptied the function once: the list was a view of the points)
        TransferFunction tf = ramp();
        tf.setPoints(tf.points(), "Ramp");
        assertEquals(ramp().points(), tf.points());
        assertFalse(tf.history().canUndo());
        assertFalse(tf.hasUnsavedEdits());
        TransferFunction2D f = new TransferFunction2D(List.of(widget(10), widget(20)));
        f.setWidgets(f.widgets());
        assertEquals(List.of(widget(10), widget(20)), f.widgets());
        assertFalse(f.history().canUndo());
        f.resetTo(f.widgets());
        assertEquals(List.of(widget(10), widget(20)), f.widgets());
        // a point or a widget set as it is (a field put back, a value entered again): no edit, the preset keeps its name,
        // and no listener is told
        int[] told = {0};
        tf.addListener(t -> told[0]++);
        tf.set(1, tf.point(1));
        assertEquals("Ramp", tf.name());
        assertFalse(tf.history().canUndo());
        assertFalse(tf.hasUnsavedEdits());
        f.addListener(t -> told[0]++);
        f.set(0, f.widget(0));
        assertFalse(f.history().canUndo());
        assertEquals(0, told[0], "a change that changes nothing was told");
        // a set that does change still is one
        tf.set(1, p(100, 0.5));
        assertNull(tf.name());
        assertTrue(tf.history().canUndo());
        assertEquals(1, told[0]);
    }

    @Test
    void aDragIsOneStepAndNoneWhileItLasts() {
        TransferFunction tf = ramp();
        tf.history().beginEdit();
        tf.history().beginEdit(); // nested, as a drag inside a larger edit
        for (int i = 1; i <= 10; i++) {
            tf.set(1, p(100 - i, 1));
            assertFalse(tf.history().canUndo(), "no undo during the drag");
            assertFalse(tf.history().undo());
        }
        tf.history().endEdit();
        assertFalse(tf.history().canUndo(), "still inside the outer edit");
        tf.history().endEdit();
        tf.history().endEdit(); // one end too many changes nothing
        assertTrue(tf.history().undo());
        assertEquals(ramp().points(), tf.points(), "one undo goes back before the whole drag");
        assertFalse(tf.history().canUndo());
        assertTrue(tf.history().redo());
        assertEquals(90, tf.point(1).value(), 0);
        // a drag that ends where it started is no step
        tf.history().beginEdit();
        tf.set(1, p(50, 1));
        tf.set(1, p(90, 1));
        tf.history().endEdit();
        assertTrue(tf.history().undo());
        assertEquals(100, tf.point(1).value(), 0, "the step undone is the earlier drag");
        assertFalse(tf.history().canUndo(), "and it was the only one");
    }

    @Test
    void anOuterEditIsOneStepWhenItsChangesComeAfterAnInnerEditThatChangedNothing() {
        // the inner edit ends where the outer one started; only the outer end makes the step
        TransferFunction tf = ramp();
        tf.history().endEdit(); // an end without a begin changes nothing
        tf.history().beginEdit();
        tf.history().beginEdit();
        tf.history().endEdit();
        tf.set(1, p(80, 1));
        tf.set(1, p(70, 1));
        assertFalse(tf.history().canUndo(), "still inside the outer edit");
        tf.history().endEdit();
        assertTrue(tf.history().undo());
        assertEquals(ramp().points(), tf.points(), "back before the outer edit's changes");
        assertFalse(tf.history().canUndo(), "in one step");
    }

    @Test
    void theOldestStepsGoPastTheLimit() {
        TransferFunction tf = ramp();
        for (int i = 1; i <= EditHistory.LIMIT + 1; i++) {
            tf.set(1, p(100 + i, 1));
        }
        int undone = 0;
        while (tf.history().undo()) {
            undone++;
        }
        assertEquals(EditHistory.LIMIT, undone);
        assertEquals(101, tf.point(1).value(), 0, "the first edit is as far back as it goes");
    }

    @Test
    void unsavedEditsAreTheDifferenceFromTheStateLastSaved() {
        TransferFunction tf = ramp();
        assertFalse(tf.hasUnsavedEdits());
        tf.add(p(50, 0.5));
        assertTrue(tf.hasUnsavedEdits());
        tf.history().undo();
        assertFalse(tf.hasUnsavedEdits(), "back where it was created");
        tf.history().redo();
        tf.history().markSaved();
        assertFalse(tf.hasUnsavedEdits());
        tf.history().undo();
        assertTrue(tf.hasUnsavedEdits(), "undone past the save");
    }

    @Test
    void lastEditFollowsOneClockForAllHistories() {
        TransferFunction a = ramp();
        TransferFunction b = ramp();
        assertEquals(0, a.history().lastEdit(), "never edited");
        a.add(p(50, 0.5));
        long t1 = a.history().lastEdit();
        b.add(p(50, 0.5));
        long t2 = b.history().lastEdit();
        assertTrue(t1 > 0 && t2 > t1, t1 + " then " + t2);
        a.history().undo();
        long t3 = a.history().lastEdit();
        assertTrue(t3 > t2, "an undo is an edit in time");
        a.history().redo();
        assertTrue(a.history().lastEdit() > t3, "so is a redo");
        long before = b.history().lastEdit();
        b.history().undo();
        b.history().undo(); // nothing to undo: the clock stays
        assertTrue(b.history().lastEdit() > before);
        long once = b.history().lastEdit();
        b.history().undo();
        assertEquals(once, b.history().lastEdit());
    }

    @Test
    void theTwoDFunctionsEditsUndoAndAResetStartsAfresh() {
        TransferFunction2D f = new TransferFunction2D(List.of(widget(10)));
        f.add(widget(20));
        f.set(0, widget(15));
        f.remove(1);
        assertTrue(f.hasUnsavedEdits());
        assertTrue(f.history().undo());
        assertEquals(List.of(widget(15), widget(20)), f.widgets());
        int[] told = {0};
        f.addListener(x -> told[0]++);
        assertTrue(f.history().undo());
        assertEquals(List.of(widget(10), widget(20)), f.widgets());
        assertEquals(1, told[0], "listeners see an undo");
        told[0] = 0;
        f.history().beginEdit();
        f.resetTo(List.of(widget(30)));
        assertEquals(1, told[0], "listeners are told of a reset");
        assertEquals(List.of(widget(30)), f.widgets());
        assertFalse(f.history().canUndo(), "nothing to undo after a reset");
        assertFalse(f.history().canRedo(), "nor to redo");
        assertFalse(f.hasUnsavedEdits(), "nothing unsaved");
        // the reset ended the edit under way: the next change is a step of its own
        f.set(0, widget(31));
        assertTrue(f.history().canUndo());
        assertTrue(f.history().undo());
        assertEquals(List.of(widget(30)), f.widgets());
    }
}
