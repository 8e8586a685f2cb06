package volvis.gui;

import java.util.ArrayList;
import java.util.List;

/**
 * Picks the resolution jump k and the step of interactive frames so that each takes at most a time
 * budget, from the measured cost of the last ones, and the stages of refinement once the interaction
 * stops.
 *
 * <p>A frame at jump k traces ⌈w/k⌉ x ⌈h/k⌉ rays, and a ray at f times the step takes about 1/f of the
 * samples. Its time is modelled as a fixed part (the frame's set-up: classifying blocks for a new transfer
 * function, starting the threads) plus a cost per unit, a unit being one ray at the full step (rays / f),
 * fitted by least squares to the last {@link #HISTORY} interactive frames; while those all had the same
 * number of units the fixed part cannot be told apart and is taken as 0. The next frame takes the first
 * {@link #LADDER} rung whose modelled time fits the budget: the finer jumps up to 4 at the step the user
 * set, then a doubled step (a coarser picture than k = 4 blurs more than a coarser step, whose jitter
 * noise goes once the drag stops), then coarser jumps, and a step four times the setting last. When no
 * rung fits (the fixed part alone is over budget), a coarser picture would save little: the choice is
 * then the first rung at which the rays cost no more than the fixed part. Until a frame has been
 * measured, k is {@link #FIRST_JUMP} at the set step.
 */
final class FrameBudget {
    /** The default budget: 30 frames a second. */
    static final double DEFAULT_MILLIS = 33;
    /** The coarsest jump: beyond it the picture is too blurred to steer by. */
    static final int MAX_JUMP = 8;
    /** The jump before anything is measured. */
    static final int FIRST_JUMP = 3;
    /** How many recent frames the model is fitted to. */
    static final int HISTORY = 8;
    /** The jumps shown on the way from an interactive frame back to full quality (k = 1 last). */
    private static final int[] STAGES = {4, 2};

    /** A resolution jump and a step multiplier (on top of the user's interactive step factor). */
    record Choice(int jump, double stepMultiplier) {
    }

    /** The choices in order of preference, finest first. */
    static final List<Choice> LADDER = List.of(new Choice(1, 1), new Choice(2, 1), new Choice(3, 1), new Choice(4, 1),
            new Choice(4, 2), new Choice(5, 2), new Choice(6, 2), new Choice(MAX_JUMP, 2), new Choice(MAX_JUMP, 4));

    private final double[] rays = new double[HISTORY];
    private final double[] nanos = new double[HISTORY];
    private int count;
    /** What the recorded frames were of ({@link #record(Object, int, int, int, double, long)}); null before any. */
    private Object kind;

    static long rays(int width, int height, int k) {
        return (long) ((width + k - 1) / k) * ((height + k - 1) / k);
    }

    /** Takes the time of an interactive frame of {@code width} x {@code height} at jump {@code k}, at the full step. */
    void record(int width, int height, int k, long frameNanos) {
        record(width, height, k, 1, frameNanos);
    }

    /**
     * Takes the time of an interactive frame of {@code kind} (what sets a ray's cost: the volume, the mode, the
     * filter, the step), as {@link #record(int, int, int, double, long)}; a frame of another kind than the last
     * starts the model afresh, and is itself left out: the earlier frames say nothing of its cost (a cubic filter's
     * rays cost several times a trilinear one's), and the first frame of a kind pays for what it sets up once (the
     * filter's coefficients, the gradient's bounds).
     */
    synchronized void record(Object kind, int width, int height, int k, double stepFactor, long frameNanos) {
        if (!java.util.Objects.equals(kind, this.kind)) {
            this.kind = kind;
            count = 0;
            return;
        }
        record(width, height, k, stepFactor, frameNanos);
    }

    /** Takes the time of an interactive frame at jump {@code k} and {@code stepFactor} times the full step. */
    synchronized void record(int width, int height, int k, double stepFactor, long frameNanos) {
        int i = count % HISTORY;
        rays[i] = rays(width, height, k) / stepFactor;
        nanos[i] = frameNanos;
        count++;
    }

    /** The model {fixed nanoseconds, nanoseconds per unit (a ray at the full step)} fitted to the recent frames; null before any. */
    synchronized double[] model() {
        int n = Math.min(count, HISTORY);
        if (n == 0) {
            return null;
        }
        double mr = 0;
        double mt = 0;
        for (int i = 0; i < n; i++) {
            mr += rays[i] / n;
            mt += nanos[i] / n;
        }
        double srr = 0;
        double srt = 0;
        for (int i = 0; i < n; i++) {
            srr += (rays[i] - mr) * (rays[i] - mr);
            srt += (rays[i] - mr) * (nanos[i] - mt);
        }
        if (srr > 0) {
            double perRay = srt / srr;
            double fixed = mt - perRay * mr;
            if (perRay > 0 && fixed >= 0) {
                return new double[] {fixed, perRay};
            }
        }
        // one ray count only, or a fit that noise made meaningless: all of the time is per ray
        return new double[] {0, mt / mr};
    }

    /**
     * The jump and step multiplier for the next interactive frame of {@code width} x {@code height} within
     * {@code budgetMillis}, when the user's interactive step factor is {@code userFactor}: the first
     * {@link #LADDER} rung that fits.
     */
    Choice choose(int width, int height, double budgetMillis, double userFactor) {
        double[] m = model();
        if (m == null) {
            return new Choice(FIRST_JUMP, 1);
        }
        double budget = budgetMillis * 1e6;
        for (Choice c : LADDER) {
            if (m[0] + m[1] * rays(width, height, c.jump()) / (userFactor * c.stepMultiplier()) <= budget) {
                return c;
            }
        }
        // over budget everywhere: no coarser than where the rays cost as much as the fixed part
        for (Choice c : LADDER) {
            if (m[1] * rays(width, height, c.jump()) / (userFactor * c.stepMultiplier()) <= m[0]) {
                return c;
            }
        }
        return LADDER.get(LADDER.size() - 1);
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
