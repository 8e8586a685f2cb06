package volvis.gui;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.function.DoubleConsumer;
import volvis.io.VolumeIO;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.GradientVolume;
import volvis.volume.JointHistogram;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/** Builds {@link Dataset}s: reading (70 % of the progress), the gradient and the 2D histogram. */
final class DatasetLoader {
    static final int JOINT_VALUE_BINS = 256;
    static final int JOINT_GRADIENT_BINS = 128;

    private DatasetLoader() {
    }

    static Dataset load(Path file, DoubleConsumer progress) throws IOException {
        volvis.io.Dataset source = VolumeIO.open(file);
        String field = source.defaultField();
        Volume v = source.read(field, 0, f -> progress.accept(0.7 * f));
        try {
            return derive(file, source, field, 0, v, TransferFunction.defaultFor(v), null, progress);
        } catch (volvis.volume.NotEnoughMemoryException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        }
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
                new ControlPoint(1500, new TFColor(1.0, 0.1, 0.05, 1))));
        TransferFunction2D tf2 = new TransferFunction2D(List.of(
                new TriangleWidget(600, 1.0, 0.15, 0.95, 0.9, 0.8),
                new TriangleWidget(1050, 1.0, 0.7, 1.0, 0.8, 0.2),
                new TriangleWidget(1300, 1.0, 1.0, 1.0, 0.2, 0.1)));
        return derive(null, null, v.name(), 0, v, tf, tf2, p -> progress.accept(0.5 + 0.5 * p));
    }

    private static Dataset derive(Path file, volvis.io.Dataset source, String field, int step, Volume v, TransferFunction tf, TransferFunction2D tf2, DoubleConsumer progress)
            throws IOException {
        checkCancelled();
        v.histogram();
        GradientVolume g = GradientVolume.of(v);
        progress.accept(0.9);
        checkCancelled();
        JointHistogram jh = JointHistogram.of(g, JOINT_VALUE_BINS, JOINT_GRADIENT_BINS);
        progress.accept(1.0);
        return new Dataset(file, source, field, step, v, g, jh, tf, tf2 != null ? tf2 : TransferFunction2D.defaultFor(g));
    }

    private static void checkCancelled() throws InterruptedIOException {
        if (Thread.currentThread().isInterrupted()) {
            throw new InterruptedIOException("load cancelled");
        }
    }
}
