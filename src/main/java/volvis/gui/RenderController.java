package volvis.gui;

import java.awt.Dimension;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import volvis.render.RaycastRenderer;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;

/**
 * Renders frames for one pane's view on the window's shared {@link FrameScheduler}, never on the
 * event thread. Requests are taken on the event thread as snapshots (copies of the transfer
 * functions, the camera's matrices) and coalesced: only the newest waiting request is rendered. A new
 * request cancels a full-quality frame still running; an interactive frame in progress is left to
 * finish, so that a fast drag still shows frames. After an interactive frame, if nothing is being
 * dragged any more, a full-quality frame follows.
 */
final class RenderController implements AutoCloseable {
    /** Timing of a shown frame, for the status bar. */
    record Stats(double millis, double framesPerSecond, boolean interactive, int width, int height, volvis.volume.Volume volume,
                 int jump, double stepFactor, boolean refinement, boolean awaitingGradient, boolean withoutGradient) {
        /**
         * The stage for the status bar: "interactive (k = 3)", "refining (k = 2)" or "full quality", and
         * "unshaded until the gradient is ready" while it is computed.
         */
        String stage() {
            String s = !interactive ? "full quality" : (refinement ? "refining" : "interactive") + " (k = " + jump
                    + (stepFactor != 1 ? ", step x " + LoadPanel.num(stepFactor) : "") + ")";
            if (awaitingGradient) {
                return s + ", unshaded until the gradient is ready";
            }
            return withoutGradient ? s + ", unshaded (no memory for the gradient)" : s;
        }
    }

    private final ViewerState state;
    private final VolumeView view;
    private final FrameScheduler scheduler;
    private final boolean ownScheduler;
    private Consumer<Stats> statsListener = s -> { };
    private final long[] recent = new long[16];
    private int recentCount;
    private volatile boolean failedOnce;
    private final FrameBudget budget = new FrameBudget();

    /** A controller with a scheduler of its own. */
    RenderController(ViewerState state, VolumeView view) {
        this(state, view, new FrameScheduler(), true);
    }

    /** A controller that shares {@code scheduler} with other panes. */
    RenderController(ViewerState state, VolumeView view, FrameScheduler scheduler) {
        this(state, view, scheduler, false);
    }

    private RenderController(ViewerState state, VolumeView view, FrameScheduler scheduler, boolean own) {
        this.state = state;
        this.view = view;
        this.scheduler = scheduler;
        this.ownScheduler = own;
    }

    void setStatsListener(Consumer<Stats> l) {
        statsListener = l;
    }

    /** Who is told of each frame shown (tests wrap it to see the frames as the window does). */
    Consumer<Stats> statsListener() {
        return statsListener;
    }

    /** Asks for a new frame at the quality the state calls for (interactive while adjusting). Event thread only. */
    void requestFrame() {
        requestFrame(state.isAdjusting());
    }

    /**
     * Asks for an interactive frame (its jump and step picked to fit the state's frame budget) or a full-quality
     * one. Event thread only.
     */
    void requestFrame(boolean interactive) {
        Dimension size = view.frameSize();
        FrameBudget.Choice c = interactive
                ? budget.choose(size.width, size.height, state.frameBudgetMillis(), state.settings().interactiveStepFactor())
                : new FrameBudget.Choice(1, 1);
        submit(c.jump(), c.stepMultiplier(), interactive, false);
    }

    /**
     * The interaction has stopped: refines from the last interactive frame's jump in stages (k = 4, 2),
     * each shown, then the full-quality frame; straight to full quality if the jump was fine already.
     * Event thread only.
     */
    void refine() {
        refineFrom(lastInteractiveJump);
    }

    /** The next stage after a frame at jump {@code k}: the first finer refinement stage, or full quality. */
    private void refineFrom(int k) {
        java.util.List<Integer> stages = FrameBudget.refinement(k);
        if (stages.isEmpty()) {
            requestFrame(false);
        } else {
            submit(stages.get(0), 1, true, true);
        }
    }

    /**
     * Counts the times the view was emptied to wait for a gradient (the 2D mode's placeholder): a frame asked for
     * before is not delivered after it. Guarded by this controller's lock, which also orders the two kinds of shown frame.
     */
    private int generation;

    /** The generation new requests carry. */
    synchronized int generation() {
        return generation;
    }

    /** The jump of the last interactive frame asked for (1 when there was none). */
    private int lastInteractiveJump = 1;

    private void submit(int jump, double stepMultiplier, boolean interactive, boolean refinement) {
        Dataset d = state.dataset();
        if (d == null || retired) {
            return;
        }
        if (interactive && !refinement) {
            lastInteractiveJump = jump;
        }
        RenderSettings.Builder b = state.settings().toBuilder().interactive(interactive).jump(jump);
        boolean awaiting = false;
        boolean without = false;
        if (state.settings().needsGradient() && d.gradient() == null) {
            Derivatives dv = d.derivatives();
            boolean drawsUnshaded = !state.settings().mode().definition().needsGradient(false);
            if (dv.failure() == null) {
                awaiting = true;
                // after the first unshaded frame of this dataset is on screen, so that the two do not share the cores
                if (!drawsUnshaded || shownVolume == d.volume()) {
                    requestGradient(d);
                }
            } else {
                without = true;
            }
            if (!drawsUnshaded) {
                // the 2D transfer function classifies by gradient magnitude: nothing to show without it
                String why = dv.failure() != null ? dv.failure() : "computing the gradient for " + state.settings().mode().displayName() + "...";
                SwingUtilities.invokeLater(() -> waitingListener.accept(why));
                // frames asked for before (of the last dataset, or of other settings) are not shown over what follows
                withdraw();
                synchronized (this) {
                    generation++;
                    // an empty view until the gradient comes, or for good where it does not fit: not the last dataset's
                    // image, nor the last mode's under this one's name; drawn with the camera of each request, so that the
                    // box turns with a drag
                    Dimension size = view.frameSize();
                    VolumeView.ShownFrame cam = view.cameraForFrame(size.width, size.height);
                    int[] black = new int[size.width * size.height];
                    java.util.Arrays.fill(black, 0xFF000000);
                    view.draw(view.takeFrame(new RenderResult(black, size.width, size.height, false, 0, 1), cam));
                    shownVolume = d.volume();
                }
                requestListener.accept(false);
                return;
            }
            // shown unshaded meanwhile (or for good, if the gradient does not fit in memory)
            b.shading(false);
        }
        if (refinement) {
            // the refinement stages only leave out pixels: each sample along their rays is as a full frame's
            b.interactiveStepFactor(1);
        } else if (interactive) {
            b.interactiveStepFactor(state.settings().interactiveStepFactor() * stepMultiplier);
        }
        Dimension size = view.frameSize();
        Scene scene = snapshot(d);
        scheduler.submit(new FrameScheduler.Request(this, scene, view.cameraForFrame(size.width, size.height), size.width, size.height,
                b.build(), refinement, awaiting, without, generation()));
        requestListener.accept(!interactive);
    }

    private Consumer<Boolean> requestListener = full -> { };

    /**
     * Told (on the event thread) of each frame asked for, true for a full-quality one, false for an interactive one or
     * none (the view waits for the gradient): a slow full frame can then be said to be on its way, until another
     * request supersedes it.
     */
    void setRequestListener(Consumer<Boolean> l) {
        requestListener = l;
    }

    /** Starts the gradient of {@code d} (if it is not done, running or failed). Event thread. */
    private void requestGradient(Dataset d) {
        Derivatives dv = d.derivatives();
        dv.request(d.title(), this, () -> gradientArrived(dv));
    }

    private Consumer<String> waitingListener = s -> { };

    /** Told (on the event thread) why no frame is drawn for now: the mode waits for the gradient, or it failed. */
    void setWaitingListener(Consumer<String> l) {
        waitingListener = l;
    }

    /** The gradient of {@code dv} is ready or failed: a failure is said once; the state tells the panels and asks for a frame. */
    private void gradientArrived(Derivatives dv) {
        Dataset d = state.dataset();
        if (d == null || d.derivatives() != dv) {
            return;
        }
        // the frames go on first: the dialog is modal
        state.gradientChanged();
        if (dv.failure() != null) {
            // once per file: the steps of a run played with shading would each fail alike, a modal dialog apiece
            Object file = d.source() != null ? d.source() : d.volume();
            if (file == failureSaidFor.get()) {
                return;
            }
            failureSaidFor = new java.lang.ref.WeakReference<>(file);
            String why = dv.failure();
            SwingUtilities.invokeLater(() -> MainWindow.reportError(view, "Shown without the gradient", why
                    + ". Shading and the 2D transfer function need it; MIP, the slicer and unshaded compositing do not."));
        }
    }

    /**
     * The file (its source, or the volume of one without) whose gradient's failure was last said, on the event thread; weakly,
     * so that it does not keep a file no pane shows (its cache of steps) alive.
     */
    private java.lang.ref.WeakReference<Object> failureSaidFor = new java.lang.ref.WeakReference<>(null);

    /** Marks this pane as the one being dragged (its frames go first), or not. */
    void setPriority(boolean on) {
        scheduler.setPriority(on ? this : null);
    }

    /** The volume of the frame on screen (an empty frame counts as the dataset's it stands in for). */
    private volatile volvis.volume.Volume shownVolume;

    /**
     * True once a frame of {@code v} has been delivered (or the empty frame standing in for it), or a frame failed since
     * it was asked for: what a run playing waits for before its next step, so that each step is seen.
     */
    boolean hasShown(volvis.volume.Volume v) {
        return shownVolume == v || failedOnce;
    }

    /** Called on the render thread with a finished frame. */
    void deliver(FrameScheduler.Request r, RenderResult result) {
        VolumeView.ShownFrame taken;
        synchronized (this) {
            if (r.generation() != generation || retired) {
                // asked for before the view was emptied to wait for a gradient: not shown over it
                return;
            }
            // drawn once the status bar says what it is (below): drawn from here, before the status, each frame showed
            // under the last one's stage until the status caught up (100-250 ms under software OpenGL)
            taken = view.takeFrame(result, r.view());
            shownVolume = r.scene().volume();
        }
        final VolumeView.ShownFrame frameTaken = taken;
        int k = r.settings().jump();
        if (result.interactive() && !r.refinement()) {
            volvis.render.RenderSettings s = r.settings();
            volvis.volume.Volume v = r.scene().volume();
            // the grid's size, not the volume: a run's steps, played, cost alike
            budget.record(java.util.List.of(v.nx(), v.ny(), v.nz(), s.mode(), s.shading(), s.interpolation(), s.step()),
                    result.width(), result.height(), k, s.interactiveStepFactor(), result.nanos());
        }
        Stats stats = stats(result, r.scene().volume(), k, result.interactive() ? r.settings().interactiveStepFactor() : 1, r.refinement(),
                r.awaitingGradient(), r.withoutGradient());
        failedOnce = false;
        SwingUtilities.invokeLater(() -> {
            if (retired) {
                return;
            }
            Dataset shown = state.dataset();
            if (r.awaitingGradient() && shown != null && shown.volume() == r.scene().volume() && shown.gradient() == null
                    && shown.derivatives().failure() == null) {
                // the unshaded frame is on screen: now the gradient
                requestGradient(shown);
            }
            statsListener.accept(stats);
            synchronized (RenderController.this) {
                // not over the empty view a newer dataset's wait for its gradient put up meanwhile (its generation)
                if (r.generation() == generation) {
                    view.draw(frameTaken);
                }
            }
            if (result.interactive() && !state.isAdjusting() && !scheduler.hasPending(this)) {
                // the interaction stopped: the next stage of refinement, each shown, always ending at full quality
                refineFrom(k);
            }
        });
    }

    /** Called on the render thread when a frame failed: one dialog, not one per frame of a drag. */
    void failed(Throwable e) {
        String msg = e.getMessage() != null ? e.getMessage() : e.toString();
        boolean first = !failedOnce;
        failedOnce = true;
        SwingUtilities.invokeLater(() -> statsListener.accept(null));
        if (first) {
            SwingUtilities.invokeLater(() -> MainWindow.reportError(view, "Rendering failed", msg));
        }
    }

    /**
     * The frame rate over the frames shown in the last second (up to 16 of them): what a user feels
     * while dragging. After a pause, or for a single frame, it is 1000 / the frame's render time.
     */
    private Stats stats(RenderResult r, volvis.volume.Volume v, int jump, double stepFactor, boolean refinement, boolean awaitingGradient,
                        boolean withoutGradient) {
        long now = System.nanoTime();
        double fps;
        synchronized (recent) {
            recent[recentCount % recent.length] = now;
            recentCount++;
            int n = 1;
            long oldest = now;
            while (n < Math.min(recentCount, recent.length)) {
                long t = recent[(recentCount - 1 - n) % recent.length];
                if (now - t > 1_000_000_000L) {
                    break;
                }
                oldest = t;
                n++;
            }
            fps = n > 1 && now > oldest ? (n - 1) / ((now - oldest) / 1e9) : 1000 / Math.max(1, r.millis());
        }
        return new Stats(r.millis(), fps, r.interactive(), r.width(), r.height(), v, jump, stepFactor, refinement, awaitingGradient,
                withoutGradient);
    }

    /** Drops this pane's frame that waits to be rendered (a pane taken away); one that renders ends unseen. */
    void withdraw() {
        scheduler.withdraw(this);
    }

    /** True once the pane is gone ({@link #retire}): no frame is asked for, delivered or refined for it any more. */
    private volatile boolean retired;

    /**
     * The pane is gone: its waiting frames are dropped, and a frame still rendering is neither shown nor followed by the
     * refinement stages and full frame nobody would see. Event thread.
     */
    void retire() {
        retired = true;
        withdraw();
    }

    /** True when no frame of this pane waits or renders (whatever its gradient does). */
    boolean framesIdle() {
        return scheduler.isIdle(this);
    }

    /**
     * True when no frame of this pane is waiting or being rendered, and none will follow by itself: the
     * gradient its settings need is neither being computed nor about to be. Event thread.
     */
    boolean isIdle() {
        Dataset d = state.dataset();
        // computing, or to be started once the unshaded frame is shown
        boolean awaiting = d != null && d.gradient() == null && d.derivatives().failure() == null && state.settings().needsGradient();
        return !awaiting && scheduler.isIdle(this);
    }

    /**
     * The scene of {@code d} with copies of its transfer functions, which the event thread may go on
     * editing while a render thread reads the copies. Event thread only.
     */
    static Scene snapshot(Dataset d) {
        return new Scene(d.volume(), d.gradient(), d.transferFunction().unnamedCopy(),
                new TransferFunction2D(d.transferFunction2D().widgets()));
    }

    /** Renders {@code scene} (a {@link #snapshot}) from a view at another size, on the calling (background) thread. */
    RenderResult renderStill(Scene scene, RenderSettings s, VolumeView.ShownFrame cam, int width, int height) {
        if (scene.gradient() == null && s.needsGradient()) {
            // a saved image is as the settings say, even before the window's gradient arrived
            scene = new Scene(scene.volume(), volvis.volume.GradientVolume.of(scene.volume()), scene.transferFunction(),
                    scene.transferFunction2D(), scene.opacityUnit());
        }
        try (RaycastRenderer still = new RaycastRenderer()) {
            return still.render(scene, VolumeView.cameraOf(cam), width, height, s.toBuilder().interactive(false).build());
        }
    }

    @Override
    public void close() {
        if (ownScheduler) {
            scheduler.close();
        }
    }
}
