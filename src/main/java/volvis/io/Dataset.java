package volvis.io;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * A file, or a series of files, opened for reading: one grid carrying named fields over time steps.
 * Opening reads headers only; {@link #read} reads one field of one step when it is asked for, so a
 * run that does not fit in memory can still be explored step by step.
 *
 * <p>Contract: {@link #fields()} is not empty, {@link #times()} has one value per step (at least
 * one), increasing; {@link #read} gives a volume on {@link #grid()} (or throws a
 * {@link FileFormatException} naming the file that is wrong) and may be called from any thread.
 */
public interface Dataset {
    /** The file the user opened (the .pvd, the folder, the header...). */
    Path file();

    /** The format's short name: avs, vti, pvd, series, nrrd, metaimage, nifti. */
    String format();

    Grid grid();

    /**
     * The fields a user can choose, in the file's order: one per scalar array; a vector array of c
     * components is offered as {@code name:0} .. {@code name:c-1} and {@code name:magnitude}.
     */
    List<FieldInfo> fields();

    /** The time value of each step (the step index where the files give none). */
    double[] times();

    default int steps() {
        return times().length;
    }

    /** The field to show first: the first that is not bookkeeping (VTK's ghost and valid-point masks). */
    default String defaultField() {
        for (FieldInfo f : fields()) {
            if (!f.bookkeeping()) {
                return f.name();
            }
        }
        return fields().get(0).name();
    }

    /** The field named {@code name}, or null. */
    default FieldInfo field(String name) {
        for (FieldInfo f : fields()) {
            if (f.name().equals(name)) {
                return f;
            }
        }
        return null;
    }

    /**
     * Why field {@code field} (null: the default, always there) of step {@code step} cannot be read, "no field 'x'
     * (fields: ...)" or "no time step n (steps 0 to m)", or null when it can: the one wording for a caller's check.
     */
    default String lacks(String field, int step) {
        if (field != null && field(field) == null) {
            return "no field '" + field + "' (fields: " + String.join(", ", fields().stream().map(FieldInfo::name).toList()) + ")";
        }
        if (step < 0 || step >= steps()) {
            return "no time step " + step + " (steps 0 to " + (steps() - 1) + ")";
        }
        return null;
    }

    /**
     * The anatomical frame the world coordinates are in, when the file says so: "RAS" (NIfTI with a
     * qform or sform, NRRD's right-anterior-superior), "LPS" (NRRD's left-posterior-superior, ITK's
     * MetaImage with an AnatomicalOrientation), "LAS"; null when the file does not say (VTK image
     * data, AVS, plain NRRD). The window's first view of a head looks at its face.
     */
    default String anatomicalFrame() {
        return null;
    }

    /** {@code d} with anatomical frame {@code frame} (or {@code d} itself for null). */
    static Dataset withAnatomicalFrame(Dataset d, String frame) {
        if (frame == null) {
            return d;
        }
        return new Dataset() {
            @Override
            public Path file() {
                return d.file();
            }

            @Override
            public String format() {
                return d.format();
            }

            @Override
            public Grid grid() {
                return d.grid();
            }

            @Override
            public List<FieldInfo> fields() {
                return d.fields();
            }

            @Override
            public double[] times() {
                return d.times();
            }

            @Override
            public String defaultField() {
                return d.defaultField();
            }

            @Override
            public String anatomicalFrame() {
                return frame;
            }

            @Override
            public Volume read(String field, int step, LoadProgress progress) throws IOException {
                return d.read(field, step, progress);
            }
        };
    }

    /** Reads field {@code field} of step {@code step} (0-based). */
    Volume read(String field, int step, LoadProgress progress) throws IOException;

    /**
     * The histogram of {@code field} over {@code steps} (those outside 0 .. steps() - 1 left out), 256 bins over their
     * joint range, in two passes that keep one step in memory at a time: the range, then the counts. {@code progress}
     * hears 0 to 1; a thread interrupted meanwhile stops with an {@link java.io.InterruptedIOException}.
     */
    default volvis.volume.Histogram histogramOver(String field, List<Integer> steps, java.util.function.DoubleConsumer progress)
            throws IOException {
        List<Integer> shown = steps.stream().filter(s -> s >= 0 && s < steps()).toList();
        int n = shown.size();
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (int k = 0; k < n; k++) {
            Volume v = read(field, shown.get(k), LoadProgress.NONE);
            lo = Math.min(lo, v.min());
            hi = Math.max(hi, v.max());
            progress.accept(0.5 * (k + 1) / n);
            stopIfInterrupted();
        }
        volvis.volume.Histogram total = null;
        for (int k = 0; k < n; k++) {
            volvis.volume.Histogram h = volvis.volume.Histogram.combined(List.of(read(field, shown.get(k), LoadProgress.NONE)), lo, hi, 256);
            total = total == null ? h : total.plus(h);
            progress.accept(0.5 + 0.5 * (k + 1) / n);
            stopIfInterrupted();
        }
        return total;
    }

    private static void stopIfInterrupted() throws java.io.InterruptedIOException {
        if (Thread.currentThread().isInterrupted()) {
            throw new java.io.InterruptedIOException("load cancelled");
        }
    }

    /** Reads the default field of the first step. */
    default Volume readDefault(LoadProgress progress) throws IOException {
        return read(defaultField(), 0, progress);
    }
}
