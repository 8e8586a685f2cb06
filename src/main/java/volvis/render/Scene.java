package volvis.render;

import java.util.Objects;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * What is rendered: a volume, its gradient (may be null when no frame needs it), the two transfer
 * functions, and the length in world units of the distance over which the transfer functions'
 * opacities hold ({@code opacityUnit}, VTK's ScalarOpacityUnitDistance): a sample taken every
 * {@code step} gets opacity 1 − (1 − a)^(step / opacityUnit).
 */
public record Scene(Volume volume, GradientVolume gradient, TransferFunction transferFunction,
                    TransferFunction2D transferFunction2D, double opacityUnit) {
    public Scene {
        Objects.requireNonNull(volume, "volume");
        Objects.requireNonNull(transferFunction, "transferFunction");
        Objects.requireNonNull(transferFunction2D, "transferFunction2D");
        if (gradient != null && gradient.volume() != volume) {
            throw new IllegalArgumentException("the gradient belongs to another volume");
        }
        if (!(opacityUnit > 0) || Double.isInfinite(opacityUnit)) {
            throw new IllegalArgumentException("the opacity unit distance must be positive: " + opacityUnit);
        }
    }

    /** A scene with the volume's {@link #defaultOpacityUnit}. */
    public Scene(Volume volume, GradientVolume gradient, TransferFunction transferFunction, TransferFunction2D transferFunction2D) {
        this(volume, gradient, transferFunction, transferFunction2D, defaultOpacityUnit(volume));
    }

    /** {@link TransferFunction#unitDistance}: one world unit for scans in millimetres, one voxel for grids in other units. */
    public static double defaultOpacityUnit(Volume v) {
        return TransferFunction.unitDistance(v);
    }
}
