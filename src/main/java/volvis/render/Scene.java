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

    /**
     * One world unit for grids whose smallest spacing lies between 0.1 and 10 units (scans in
     * millimetres, most test data: VTK's default, so our frames match the anchor's); otherwise one
     * voxel, the smallest spacing (a simulation in metres or kilometres, a grid in light years), so
     * that the same preset gives the same look whatever the units.
     */
    public static double defaultOpacityUnit(Volume v) {
        double[] s = v.spacing();
        double min = Math.min(s[0], Math.min(s[1], s[2]));
        return min >= 0.1 && min <= 10 ? 1 : min;
    }
}
