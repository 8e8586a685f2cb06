package volvis.gui;

import java.util.ArrayList;
import java.util.List;

/**
 * Picks the resolution jump k of interactive frames so that each takes at most a time budget, from the
 * measured cost of the last ones, and the stages of refinement once the interaction stops.
 *
 * <p>A frame at jump k traces ⌈w/k⌉ x ⌈h/k⌉ rays; its time is nearly proportional to that count, so
 * each interactive frame gives a cost per ray (smoothed over the last few, since successive frames of a
 * drag see similar views), and the next frame takes the smallest k whose rays fit the budget. Until a
 * frame has been measured, k is {@link #FIRST_JUMP}.
 */
final class FrameBudget {
    /** The default budget: 30 frames a second. */
    static final double DEFAULT_MILLIS = 33;
    /** The coarsest jump: beyond it the picture is too blurred to steer by. */
    static final int MAX_JUMP = 8;
    /** The jump before anything is measured. */
    static final int FIRST_JUMP = 3;
    /** The jumps shown on the way from an interactive frame back to full quality (k = 1 last). */
    private static final int[] STAGES = {4, 2};

    private double nanosPerRay = Double.NaN;

    static long rays(int width, int height, int k) {
        return (long) ((width + k - 1) / k) * ((height + k - 1) / k);
    }

    /** Takes the time of an interactive frame of {@code width} x {@code height} at jump {@code k}. */
    synchronized void record(int width, int height, int k, long nanos) {
        double cost = nanos / (double) rays(width, height, k);
        // halfway towards the newest: follows a change of view within a few frames, one odd frame moves it little
        nanosPerRay = Double.isNaN(nanosPerRay) ? cost : 0.5 * (nanosPerRay + cost);
    }

    /** The jump for the next interactive frame of {@code width} x {@code height} within {@code budgetMillis}. */
    synchronized int jump(int width, int height, double budgetMillis) {
        if (Double.isNaN(nanosPerRay)) {
            return FIRST_JUMP;
        }
        for (int k = 1; k < MAX_JUMP; k++) {
            if (rays(width, height, k) * nanosPerRay <= budgetMillis * 1e6) {
                return k;
            }
        }
        return MAX_JUMP;
    }

    /**
     * The jumps to show, in order, after an interactive frame at jump {@code k} once the interaction
     * has stopped: the refinement stages finer than k; the full-quality frame (k = 1) follows them.
     */
    static List<Integer> refinement(int k) {
        List<Integer> stages = new ArrayList<>();
        for (int s : STAGES) {
            if (s < k) {
                stages.add(s);
            }
        }
        return stages;
    }
}
