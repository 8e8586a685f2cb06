package volvis.gui;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.DoubleConsumer;
import volvis.io.VolumeIO;
import volvis.tf.ControlPoint;
import volvis.tf.DefaultTransferFunctions;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.GradientVolume;
import volvis.volume.Histogram;
import volvis.volume.JointHistogram;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/** Builds {@link Dataset}s: reading (most of the progress), the histogram and default transfer functions, the gradient if asked. */
final class DatasetLoader {
    static final int JOINT_VALUE_BINS = 256;
    static final int JOINT_GRADIENT_BINS = 128;

    private DatasetLoader() {
    }

    /**
     * Opens {@code file} at its default field and first step, without the gradient: the window shows
     * it unshaded at once and computes the gradient in the background if the mode needs it.
     */
    static Dataset load(Path file, DoubleConsumer progress) throws IOException {
        volvis.io.Dataset source = VolumeIO.open(file);
        return forStep(source, source.defaultField(), 0, null, null, null, false, progress);
    }

    /**
     * Field {@code field} of step {@code step} of {@code source} with what the window derives from it;
     * {@code tf} and {@code tf2} (the field's, when it was shown before) or, if null, the data's
     * defaults over {@code allSteps} (the field's histogram over the run) or the step's histogram.
     * With {@code gradientNow} the gradient and joint histogram are computed here (the pane's mode
     * needs them for its next frame: stepping through time with shading); otherwise later, on request,
     * and a null {@code tf2} becomes a placeholder that the 2D default fills then.
     */
    static Dataset forStep(volvis.io.Dataset source, String field, int step, TransferFunction tf, TransferFunction2D tf2,
                           Histogram allSteps, boolean gradientNow, DoubleConsumer progress) throws IOException {
        Volume v = source.read(field, step, f -> progress.accept((gradientNow ? 0.7 : 0.9) * f));
        // the step's own histogram is made here even when the one over all steps is shown: the Explore tab and a
        // switch back to this step's scope ask for it on the event thread, which must not pass over the voxels
        Histogram own = v.histogram();
        Histogram h = allSteps != null ? allSteps : own;
        try {
            checkCancelled();
            TransferFunction t1 = tf != null ? tf : DefaultTransferFunctions.forVolume(v, h, TransferFunction.unitDistance(v));
            // a placeholder left by an earlier lazy step (never filled, never edited) still wants the default
            boolean unset = tf2 == null || (tf2.size() == 0 && !tf2.history().canUndo());
            if (!gradientNow) {
                TransferFunction2D t2 = tf2 != null ? tf2 : new TransferFunction2D(List.of());
                progress.accept(1.0);
                return new Dataset(source.file(), source, field, step, v, Derivatives.later(v, h, unset ? t2 : null), h, t1, t2);
            }
            long t0 = System.nanoTime();
            GradientVolume g;
            try {
                g = GradientVolume.of(v);
            } catch (java.util.concurrent.CancellationException e) {
                throw new InterruptedIOException("load cancelled");
            } catch (volvis.volume.NotEnoughMemoryException e) {
                // no room for this step's gradient beside what is held: the step is shown as a file is when that
                // happens, unshaded, its gradient asked for later (when it may fit, or is refused and said so)
                TransferFunction2D t2 = tf2 != null ? tf2 : new TransferFunction2D(List.of());
                progress.accept(1.0);
                return new Dataset(source.file(), source, field, step, v, Derivatives.later(v, h, unset ? t2 : null), h, t1, t2);
            }
            progress.accept(0.9);
            checkCancelled();
            JointHistogram jh = JointHistogram.of(g, JOINT_VALUE_BINS, JOINT_GRADIENT_BINS);
            progress.accept(1.0);
            double[] s = v.spacing();
            TransferFunction2D t2 = unset ? DefaultTransferFunctions.twoD(g, jh, h, Math.min(s[0], Math.min(s[1], s[2]))) : tf2;
            return new Dataset(source.file(), source, field, step, v, Derivatives.computed(g, jh, (System.nanoTime() - t0) / 1e9), h, t1, t2);
        } catch (volvis.volume.NotEnoughMemoryException e) {
            throw new IOException(source.file() + ": " + e.getMessage(), e);
        }
    }

    /** The histogram of {@code field} over every step of {@code source}, read one step at a time ({@link volvis.io.Dataset#histogramOver}). */
    static Histogram histogramOverSteps(volvis.io.Dataset source, String field, DoubleConsumer progress) throws IOException {
        return source.histogramOver(field, java.util.stream.IntStream.range(0, source.steps()).boxed().toList(), progress);
    }

    /** The built-in head phantom with transfer functions made for it. */
    static Dataset defaultDataset(DoubleConsumer progress) throws IOException {
        Volume v = Phantoms.sheppLoganHead(128);
        progress.accept(0.5);
        TransferFunction tf = new TransferFunction(List.of(
                new ControlPoint(0, new TFColor(0, 0, 0, 0)),
                new ControlPoint(150, new TFColor(0.3, 0.1, 0.1, 0)),
                new ControlPoint(200, new TFColor(0.8, 0.45, 0.4, 0.004)),
                new ControlPoint(250, new TFColor(0.8, 0.45, 0.4, 0)),
                new ControlPoint(300, new TFColor(0.3, 0.6, 1.0, 0.3)),
                new ControlPoint(360, new TFColor(0.3, 0.6, 1.0, 0)),
                new ControlPoint(900, new TFColor(0.9, 0.85, 0.75, 0)),
                new ControlPoint(1000, new TFColor(0.95, 0.9, 0.8, 0.04)),
                new ControlPoint(1050, new TFColor(1.0, 0.8, 0.2, 0)),
                new ControlPoint(1100, new TFColor(1.0, 0.8, 0.2, 0.6)),
                new ControlPoint(1300, new TFColor(1.0, 0.3, 0.1, 0.6)),
                new ControlPoint(1400, new TFColor(1.0, 0.1, 0.05, 1)),
                new ControlPoint(1500, new TFColor(1.0, 0.1, 0.05, 1))), "Head phantom");
        TransferFunction2D tf2 = new TransferFunction2D(List.of(
                new TriangleWidget(600, 1.0, 0.15, 0.95, 0.9, 0.8),
                new TriangleWidget(1050, 1.0, 0.7, 1.0, 0.8, 0.2),
                new TriangleWidget(1300, 1.0, 1.0, 1.0, 0.2, 0.1)));
        return derive(v, tf, tf2, p -> progress.accept(0.5 + 0.5 * p));
    }

    private static Dataset derive(Volume v, TransferFunction tf, TransferFunction2D tf2, DoubleConsumer progress)
            throws IOException {
        checkCancelled();
        v.histogram();
        long t0 = System.nanoTime();
        GradientVolume g = GradientVolume.of(v);
        progress.accept(0.9);
        checkCancelled();
        JointHistogram jh = JointHistogram.of(g, JOINT_VALUE_BINS, JOINT_GRADIENT_BINS);
        progress.accept(1.0);
        return new Dataset(null, null, v.name(), 0, v, Derivatives.computed(g, jh, (System.nanoTime() - t0) / 1e9), v.histogram(), tf,
                tf2 != null ? tf2 : TransferFunction2D.defaultFor(g));
    }

    private static void checkCancelled() throws InterruptedIOException {
        if (Thread.currentThread().isInterrupted()) {
            throw new InterruptedIOException("load cancelled");
        }
    }
}
