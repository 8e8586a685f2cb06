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
    record Stats(double millis, double framesPerSecond, boolean interactive, int width, int height, volvis.volume.Volume volume) {
    }

    private final ViewerState state;
    private final VolumeView view;
    private final FrameScheduler scheduler;
    private final boolean ownScheduler;
    private Consumer<Stats> statsListener = s -> { };
    private final long[] recent = new long[16];
    private int recentCount;
    private volatile boolean failedOnce;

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

    /** Asks for a new frame at the quality the state calls for (interactive while adjusting). Event thread only. */
    void requestFrame() {
        requestFrame(state.isAdjusting());
    }

    void requestFrame(boolean interactive) {
        Dataset d = state.dataset();
        if (d == null) {
            return;
        }
        Dimension size = view.frameSize();
        Scene scene = snapshot(d);
        RenderSettings s = state.settings().toBuilder().interactive(interactive).build();
        scheduler.submit(new FrameScheduler.Request(this, scene, view.cameraForFrame(size.width, size.height), size.width, size.height, s));
    }

    /** Marks this pane as the one being dragged (its frames go first), or not. */
    void setPriority(boolean on) {
        scheduler.setPriority(on ? this : null);
    }

    /** Called on the render thread with a finished frame. */
    void deliver(FrameScheduler.Request r, RenderResult result) {
        view.showFrame(result, r.view().modelview(), r.view().projection());
        Stats stats = stats(result, r.scene().volume());
        failedOnce = false;
        SwingUtilities.invokeLater(() -> {
            statsListener.accept(stats);
            if (result.interactive() && !state.isAdjusting() && !scheduler.hasPending(this)) {
                requestFrame(false);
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
    private Stats stats(RenderResult r, volvis.volume.Volume v) {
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
        return new Stats(r.millis(), fps, r.interactive(), r.width(), r.height(), v);
    }

    /** True when no frame of this pane is waiting or being rendered. */
    boolean isIdle() {
        return scheduler.isIdle(this);
    }

    /**
     * The scene of {@code d} with copies of its transfer functions, which the event thread may go on
     * editing while a render thread reads the copies. Event thread only.
     */
    static Scene snapshot(Dataset d) {
        return new Scene(d.volume(), d.gradient(), new TransferFunction(d.transferFunction().points()),
                new TransferFunction2D(d.transferFunction2D().widgets()));
    }

    /** Renders {@code scene} (a {@link #snapshot}) from a view at another size, on the calling (background) thread. */
    RenderResult renderStill(Scene scene, RenderSettings s, VolumeView.ShownFrame cam, int width, int height) {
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
