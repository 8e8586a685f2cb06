package volvis.gui;

import java.util.ArrayList;
import java.util.List;
import javax.swing.JComponent;
import javax.swing.RepaintManager;
import org.assertj.swing.edt.FailOnThreadViolationRepaintManager;
import org.assertj.swing.exception.EdtViolationException;

/**
 * Catches the window's Swing components changed off the event thread while a window test runs: AssertJ Swing's
 * check of each repaint and revalidation of a showing component (calls that Swing allows from any thread, such as
 * {@code repaint()}, are let through), kept instead of thrown in the offending thread, where a worker's executor
 * would swallow it, so that the test's clean-up ({@link GuiTestSupport#cleanUp}) fails with where it happened.
 * A refused repaint is not added (the test fails anyway).
 */
final class EventThreadCheck extends FailOnThreadViolationRepaintManager {
    private static final List<String> FOUND = new ArrayList<>();
    private static boolean installed;

    private EventThreadCheck() {
    }

    /** Puts the check in place for the rest of the run (once; each window test asks). */
    static synchronized void watch() {
        if (!installed) {
            RepaintManager.setCurrentManager(new EventThreadCheck());
            installed = true;
        }
    }

    /** The violations seen since the last call, each with its thread and stack; cleared. */
    static synchronized List<String> takeFound() {
        List<String> found = new ArrayList<>(FOUND);
        FOUND.clear();
        return found;
    }

    private static synchronized void keep(EdtViolationException e) {
        StringBuilder sb = new StringBuilder("a Swing component changed on thread " + Thread.currentThread().getName() + ":");
        for (StackTraceElement s : e.getStackTrace()) {
            sb.append("\n    at ").append(s);
        }
        FOUND.add(sb.toString());
    }

    @Override
    public void addDirtyRegion(JComponent c, int x, int y, int w, int h) {
        try {
            super.addDirtyRegion(c, x, y, w, h);
        } catch (EdtViolationException e) {
            keep(e);
        }
    }

    @Override
    public synchronized void addInvalidComponent(JComponent c) {
        try {
            super.addInvalidComponent(c);
        } catch (EdtViolationException e) {
            keep(e);
        }
    }
}
