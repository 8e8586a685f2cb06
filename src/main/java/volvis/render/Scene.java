package volvis.render;

import java.util.Objects;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * What is rendered: a volume, its gradient (may be null when no frame needs it) and the two transfer
 * functions.
 */
public record Scene(Volume volume, GradientVolume gradient, TransferFunction transferFunction,
                    TransferFunction2D transferFunction2D) {
    public Scene {
        Objects.requireNonNull(volume, "volume");
        Objects.requireNonNull(transferFunction, "transferFunction");
        Objects.requireNonNull(transferFunction2D, "transferFunction2D");
        if (gradient != null && gradient.volume() != volume) {
            throw new IllegalArgumentException("the gradient belongs to another volume");
        }
    }
}
