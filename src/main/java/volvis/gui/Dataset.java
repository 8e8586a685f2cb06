package volvis.gui;

import java.nio.file.Path;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Histogram;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * A loaded dataset with everything derived from it that the window needs, built in the background
 * so that the window swaps it in at once: the field {@code field} of step {@code step} of
 * {@code source} (the opened file, for its other fields and steps). {@code histogram} is what the 1D
 * editor shows: the step's, or the field's over all steps. {@code file} and {@code source}
 * are null for the built-in default. {@code derivatives} (the gradient and joint histogram) may still
 * be on their way.
 */
record Dataset(Path file, volvis.io.Dataset source, String field, int step, Volume volume, Derivatives derivatives,
               Histogram histogram, TransferFunction transferFunction, TransferFunction2D transferFunction2D) {
    /** The gradient, or null while it is not computed ({@link Derivatives#request}). */
    GradientVolume gradient() {
        return derivatives.gradient();
    }

    /** The value x gradient-magnitude histogram, or null while the gradient is not computed. */
    JointHistogram jointHistogram() {
        return derivatives.joint();
    }

    /** The same step with other transfer functions (shared with another pane, or copies). */
    Dataset withTransferFunctions(TransferFunction tf, TransferFunction2D tf2) {
        return new Dataset(file, source, field, step, volume, derivatives, histogram, tf, tf2);
    }

    /**
     * True if either transfer function changed since it was created, loaded or saved: worth asking
     * before the dataset is replaced or the window closes.
     */
    boolean hasUnsavedEdits() {
        return transferFunction.hasUnsavedEdits() || transferFunction2D.hasUnsavedEdits();
    }

    /** The same step with {@code h} as the histogram the 1D editor shows (the step's, or the field's over all steps). */
    Dataset withHistogram(Histogram h) {
        return new Dataset(file, source, field, step, volume, derivatives, h, transferFunction, transferFunction2D);
    }

    /** The time value of the step shown (the step index for a file without times). */
    double time() {
        return source != null ? source.times()[step] : step;
    }

    /** "impact-a.pvd · tev · step 3 (t = 33648)", for a pane's corner. */
    String label() {
        StringBuilder b = new StringBuilder(title());
        if (source != null && source.fields().size() > 1) {
            b.append("  ·  ").append(field);
        }
        if (source != null && source.steps() > 1) {
            b.append("  ·  step ").append(step).append(" (t = ").append(LoadPanel.num(time())).append(')');
        }
        return b.toString();
    }

    String title() {
        return file != null ? file.getFileName().toString() : "built-in head phantom";
    }

    /** "NRRD", "VTK image data" ... for the Load tab. */
    String formatName() {
        if (source == null) {
            return "generated";
        }
        return switch (source.format()) {
            case "avs" -> "AVS field (.fld)";
            case "vti" -> "VTK image data (.vti)";
            case "pvd" -> "ParaView collection (.pvd)";
            case "series" -> "numbered files";
            case "nrrd" -> "NRRD";
            case "metaimage" -> "MetaImage";
            case "nifti" -> "NIfTI";
            default -> source.format();
        };
    }
}
