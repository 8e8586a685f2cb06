package volvis.gui;

import java.nio.file.Path;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * A loaded dataset with everything derived from it that the window needs, built in the background
 * so that the window swaps it in at once: the field {@code field} of step {@code step} of
 * {@code source} (the opened file, for its other fields and steps). {@code file} and {@code source}
 * are null for the built-in default.
 */
record Dataset(Path file, volvis.io.Dataset source, String field, int step, Volume volume, GradientVolume gradient,
               JointHistogram jointHistogram, TransferFunction transferFunction, TransferFunction2D transferFunction2D) {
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
