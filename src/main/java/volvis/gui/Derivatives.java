package volvis.gui;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import javax.swing.SwingUtilities;
import volvis.tf.DefaultTransferFunctions;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Histogram;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * The gradient of one dataset's volume and its joint (value x gradient magnitude) histogram, which
 * only shading, the 2D transfer function and its editor need. Either computed with the dataset, or
 * computed on demand in the background ({@link #request}): the window then shows a volume as soon
 * as its values are read, unshaded, and shades it once the gradient is ready. A volume too large
 * for its gradient stays viewable in the modes that do not need one; {@link #failure()} says why.
 *
 * <p>A dataset made before its gradient may carry a placeholder 2D transfer function (no widgets);
 * when the gradient arrives, the data-driven default fills it unless the user has edited it since.
 */
final class Derivatives {
    /** One computation at a time: each already uses every core. (Package-private: a test holds it up.) */
    static final ExecutorService WORKER = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "volvis-gradient");
        t.setDaemon(true);
        return t;
    });

    private final Volume volume;
    private final Histogram histogram;
    private final TransferFunction2D placeholder;
    private volatile GradientVolume gradient;
    private volatile JointHistogram joint;
    private volatile String failure;
    private volatile double seconds;
    private volatile java.util.function.DoubleConsumer progress;
    // written on the event thread only
    private volatile Future<?> task;
    private final Map<Object, Runnable> waiting = new LinkedHashMap<>();

    private Derivatives(Volume volume, Histogram histogram, TransferFunction2D placeholder) {
        this.volume = volume;
        this.histogram = histogram;
        this.placeholder = placeholder;
    }

    /** Derivatives already computed (the loader did it, because the first frame needs them). */
    static Derivatives computed(GradientVolume g, JointHistogram jh, double seconds) {
        Derivatives d = new Derivatives(g.volume(), null, null);
        d.gradient = g;
        d.joint = jh;
        d.seconds = seconds;
        return d;
    }

    /**
     * Derivatives of {@code v} to be computed when first {@link #request requested}; {@code placeholder},
     * if not null, is the empty 2D transfer function to fill with the default over {@code h} then.
     */
    static Derivatives later(Volume v, Histogram h, TransferFunction2D placeholder) {
        return new Derivatives(v, h, placeholder);
    }

    /** The gradient, or null while it is not computed (or could not be). */
    GradientVolume gradient() {
        return gradient;
    }

    /** The joint histogram, or null while the gradient is not computed. */
    JointHistogram joint() {
        return joint;
    }

    /** Why the gradient could not be computed ("FILE: the gradient needs 3.0 GB ..."), or null. */
    String failure() {
        return failure;
    }

    /** True from a request until its result (or failure) is handed over on the event thread. */
    boolean isComputing() {
        return task != null && gradient == null && failure == null;
    }

    /**
     * Who is told the computation's progress, 0 to 1 (from the worker thread; null for nobody). The
     * gradient's two passes are most of it, the joint histogram the rest.
     */
    void onProgress(java.util.function.DoubleConsumer p) {
        progress = p;
    }

    private void report(double f) {
        java.util.function.DoubleConsumer p = progress;
        if (p != null) {
            p.accept(f);
        }
    }

    /** Seconds the gradient and joint histogram took (0 until they are computed). */
    double seconds() {
        return seconds;
    }

    /**
     * Starts the computation in the background unless it is done, running or failed, and runs
     * {@code done} on the event thread once it has finished, successfully or not ({@code owner}'s
     * latest {@code done} only, however often it asks meanwhile). Nothing happens if it has finished
     * already. Event thread only.
     */
    void request(String fileName, Object owner, Runnable done) {
        if (gradient != null || failure != null) {
            return;
        }
        waiting.put(owner, done);
        if (task != null) {
            return;
        }
        // said at once, on the event thread: the worker's first report may come only when it is nearly done
        report(0);
        task = WORKER.submit(() -> {
            long t0 = System.nanoTime();
            try {
                GradientVolume g = GradientVolume.of(volume, f -> report(0.75 * f));
                JointHistogram jh = JointHistogram.of(g, DatasetLoader.JOINT_VALUE_BINS, DatasetLoader.JOINT_GRADIENT_BINS);
                report(1);
                TransferFunction2D def = null;
                if (placeholder != null) {
                    double[] s = volume.spacing();
                    def = DefaultTransferFunctions.twoD(g, jh, histogram, Math.min(s[0], Math.min(s[1], s[2])));
                }
                seconds = (System.nanoTime() - t0) / 1e9;
                TransferFunction2D fill = def;
                SwingUtilities.invokeLater(() -> finish(g, jh, fill, null));
            } catch (CancellationException e) {
                // cancelled: cancel() has forgotten this task already
            } catch (volvis.volume.NotEnoughMemoryException | IllegalArgumentException | OutOfMemoryError e) {
                String why = fileName + ": " + (e instanceof OutOfMemoryError ? "not enough memory for the gradient" : e.getMessage());
                SwingUtilities.invokeLater(() -> finish(null, null, null, why));
            }
        });
    }

    private void finish(GradientVolume g, JointHistogram jh, TransferFunction2D fill, String why) {
        if (g != null) {
            // the placeholder takes the default unless the user has put widgets in it since
            if (fill != null && placeholder.size() == 0 && !placeholder.history().canUndo()) {
                placeholder.resetTo(fill.widgets());
            }
            joint = jh;
            gradient = g;
        } else {
            failure = why;
        }
        List<Runnable> run = new ArrayList<>(waiting.values());
        waiting.clear();
        for (Runnable r : run) {
            r.run();
        }
    }

    /** Stops a computation in progress (the dataset was replaced); a later request starts again. Event thread. */
    void cancel() {
        if (task != null && !task.isDone()) {
            task.cancel(true);
            task = null;
            waiting.clear();
        }
    }
}
