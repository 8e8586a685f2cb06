package volvis.gui;

import java.util.LinkedHashMap;
import java.util.concurrent.CancellationException;
import volvis.render.RaycastRenderer;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.render.Scene;

/**
 * One render thread (and one renderer on all cores) shared by every pane of the window, so that panes
 * take turns instead of fighting over the cores. Each pane has at most one waiting request (a newer
 * one replaces it). The next frame is the pane being dragged's, then any interactive frame, then the
 * oldest waiting full-quality frame. An interactive request pre-empts a full-quality frame in
 * progress (which goes back in the queue unless its pane asked for a newer one), so that the pane
 * under the mouse stays fluid while the others catch up when it stops.
 */
final class FrameScheduler implements AutoCloseable {
    /**
     * One frame to render. A {@code refinement} frame (a coarse stage on the way back to full quality
     * after a drag) is interactive in its settings but may be pre-empted as a full-quality frame is.
     */
    record Request(RenderController owner, Scene scene, VolumeView.ShownFrame view, int width, int height, RenderSettings settings,
                   boolean refinement, boolean awaitingGradient, boolean withoutGradient, int generation) {
        /** True if a newer request may cancel this one while it renders. */
        boolean preemptible() {
            return !settings.interactive() || refinement;
        }
    }

    private final RaycastRenderer renderer = new RaycastRenderer();
    private final Thread worker;
    private final Object lock = new Object();
    private final LinkedHashMap<RenderController, Request> pending = new LinkedHashMap<>();
    private Request running;
    private RenderController priority;
    private boolean closed;

    FrameScheduler() {
        worker = new Thread(this::loop, "volvis-render-scheduler");
        worker.setDaemon(true);
        worker.start();
    }

    void submit(Request r) {
        synchronized (lock) {
            pending.remove(r.owner());
            pending.put(r.owner(), r);
            if (running != null && running.preemptible()
                    && (running.owner() == r.owner() || (r.settings().interactive() && !r.refinement()))) {
                renderer.cancel();
            }
            lock.notifyAll();
        }
    }

    /** The pane whose frames go first (the one being dragged), or null. */
    void setPriority(RenderController c) {
        synchronized (lock) {
            priority = c;
        }
    }

    /**
     * Drops the request of {@code c} that waits, if any; one that renders is left to end (its pane ignores it), and is
     * not put back if a newer frame pre-empts it.
     */
    void withdraw(RenderController c) {
        synchronized (lock) {
            pending.remove(c);
            if (running != null && running.owner() == c) {
                runningWithdrawn = true;
            }
        }
    }

    /** True once the request rendering has been withdrawn (guarded by the lock; reset when the next starts). */
    private boolean runningWithdrawn;

    boolean isIdle(RenderController c) {
        synchronized (lock) {
            return !pending.containsKey(c) && (running == null || running.owner() != c);
        }
    }

    boolean hasPending(RenderController c) {
        synchronized (lock) {
            return pending.containsKey(c);
        }
    }

    private int score(Request r) {
        return (r.owner() == priority ? 2 : 0) + (r.settings().interactive() ? 1 : 0);
    }

    /** The request to render next; the lock is held and {@code pending} is not empty. */
    private Request take() {
        Request best = null;
        for (Request r : pending.values()) {
            // ties go to the oldest: the map keeps the order of submission
            if (best == null || score(r) > score(best)) {
                best = r;
            }
        }
        pending.remove(best.owner());
        return best;
    }

    private void loop() {
        while (true) {
            Request r;
            synchronized (lock) {
                while (pending.isEmpty() && !closed) {
                    try {
                        lock.wait();
                    } catch (InterruptedException e) {
                        return;
                    }
                }
                if (closed) {
                    return;
                }
                r = take();
                running = r;
                runningWithdrawn = false;
            }
            try {
                // interactive frames (a drag, a run playing) leave one core to the event thread, so that
                // painting and input keep up; full-quality frames use them all
                int threads = r.settings().interactive() ? Math.max(1, renderer.threads() - 1) : renderer.threads();
                RenderResult result = renderer.render(r.scene(), VolumeView.cameraOf(r.view()), r.width(), r.height(), r.settings(), threads);
                r.owner().deliver(r, result);
            } catch (CancellationException preempted) {
                synchronized (lock) {
                    // put back unless its pane has asked for a newer frame meanwhile, or no longer wants it
                    if (!pending.containsKey(r.owner()) && !closed && !runningWithdrawn) {
                        pending.put(r.owner(), r);
                    }
                }
            } catch (RuntimeException | OutOfMemoryError e) {
                synchronized (lock) {
                    if (closed) {
                        // the window closed while this frame rendered: nothing to report
                        return;
                    }
                }
                r.owner().failed(e);
            } finally {
                synchronized (lock) {
                    running = null;
                }
            }
        }
    }

    @Override
    public void close() {
        synchronized (lock) {
            closed = true;
            pending.clear();
            lock.notifyAll();
        }
        renderer.close();
    }
}
