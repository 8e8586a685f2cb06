package volvis.gui;

import java.awt.Dimension;
import java.util.concurrent.CancellationException;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import volvis.render.RaycastRenderer;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;

/**
 * Renders frames for the view on a background thread, never on the event thread. Requests are taken
 * on the event thread as snapshots (copies of the transfer functions, the camera's matrices) and
 * coalesced: only the newest waiting request is rendered. A new request cancels a full-quality frame
 * still running; an interactive frame in progress is left to finish, so that a fast drag still shows
 * frames. After an interactive frame, if nothing is being dragged any more, a full-quality frame follows.
 */
final class RenderController implements AutoCloseable {
    /** Timing of a shown frame, for the status bar. */
    record Stats(double millis, double framesPerSecond, boolean interactive, int width, int height) {
    }

    private record Request(Scene scene, VolumeView.ShownFrame view, int width, int height, RenderSettings settings) {
    }

    private final ViewerState state;
    private final VolumeView view;
    private final RaycastRenderer renderer = new RaycastRenderer();
    private final Thread worker;
    private final Object lock = new Object();
    private Request pending;
    private boolean runningFull;
    private boolean busy;
    private boolean closed;
    private Consumer<Stats> statsListener = s -> { };
    private final long[] recent = new long[16];
    private int recentCount;

    RenderController(ViewerState state, VolumeView view) {
        this.state = state;
        this.view = view;
        this.worker = new Thread(this::loop, "volvis-render-controller");
        worker.setDaemon(true);
        worker.start();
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
        RenderSettings s = state.settings().withInteractive(interactive);
        Request r = new Request(scene, view.cameraForFrame(size.width, size.height), size.width, size.height, s);
        synchronized (lock) {
            pending = r;
            if (runningFull) {
                renderer.cancel();
            }
            lock.notifyAll();
        }
    }

    private void loop() {
        while (true) {
            Request r;
            synchronized (lock) {
                while (pending == null && !closed) {
                    try {
                        lock.wait();
                    } catch (InterruptedException e) {
                        return;
                    }
                }
                if (closed) {
                    return;
                }
                r = pending;
                pending = null;
                busy = true;
                runningFull = !r.settings().interactive();
            }
            try {
                RenderResult result = renderer.render(r.scene(), VolumeView.cameraOf(r.view()), r.width(), r.height(), r.settings());
                view.showFrame(result, r.view().modelview(), r.view().projection());
                Stats stats = stats(result);
                SwingUtilities.invokeLater(() -> {
                    statsListener.accept(stats);
                    if (result.interactive() && !state.isAdjusting()) {
                        synchronized (lock) {
                            if (pending != null) {
                                return;
                            }
                        }
                        requestFrame(false);
                    }
                });
            } catch (CancellationException superseded) {
                // a newer request is waiting; it is taken on the next turn
            } catch (RuntimeException | OutOfMemoryError e) {
                String msg = e.getMessage() != null ? e.getMessage() : e.toString();
                SwingUtilities.invokeLater(() -> statsListener.accept(null));
                SwingUtilities.invokeLater(() -> MainWindow.reportError(view, "Rendering failed", msg));
            } finally {
                synchronized (lock) {
                    runningFull = false;
                    busy = false;
                }
            }
        }
    }

    /**
     * The frame rate over the frames shown in the last second (up to 16 of them): what a user feels
     * while dragging. After a pause, or for a single frame, it is 1000 / the frame's render time.
     */
    private Stats stats(RenderResult r) {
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
        return new Stats(r.millis(), fps, r.interactive(), r.width(), r.height());
    }

    /** True when no frame is waiting or being rendered. */
    boolean isIdle() {
        synchronized (lock) {
            return pending == null && !busy;
        }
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
            return still.render(scene, VolumeView.cameraOf(cam), width, height, s.withInteractive(false));
        }
    }

    @Override
    public void close() {
        synchronized (lock) {
            closed = true;
            lock.notifyAll();
        }
        renderer.close();
    }
}
