package volvis.gui;

import java.nio.file.Path;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * A loaded dataset with everything derived from it that the window needs, built in the background
 * so that the window swaps it in at once. {@code file} is null for the built-in default.
 */
record Dataset(Path file, Volume volume, GradientVolume gradient, JointHistogram jointHistogram,
               TransferFunction transferFunction, TransferFunction2D transferFunction2D) {
    String title() {
        return file != null ? file.getFileName().toString() : "built-in head phantom";
    }
}
