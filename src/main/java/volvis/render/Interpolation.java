package volvis.render;

import volvis.volume.CubicKernel;

/**
 * How a sample between voxels is reconstructed, value and gradient alike. Nearest and trilinear read
 * the voxels (and {@link volvis.volume.GradientVolume}'s central differences for the gradient); the two
 * cubic filters are {@link volvis.volume.TricubicVolume}'s, whose gradient is the analytic derivative
 * of the cubic reconstruction.
 */
public enum Interpolation {
    NEAREST("nearest", "Nearest", null),
    TRILINEAR("trilinear", "Trilinear", null),
    /** The uniform cubic B-spline on Unser's prefiltered coefficients: interpolating, C², reproduces cubics. */
    CUBIC_BSPLINE("cubic-bspline", "Cubic B-spline", CubicKernel.B_SPLINE),
    /** Catmull-Rom (Keys, a = −1/2): interpolating, C¹, reproduces quadratics, overshoots at edges. */
    CATMULL_ROM("catmull-rom", "Catmull-Rom", CubicKernel.CATMULL_ROM);

    private final String cliName;
    private final String displayName;
    private final CubicKernel kernel;

    Interpolation(String cliName, String displayName, CubicKernel kernel) {
        this.cliName = cliName;
        this.displayName = displayName;
        this.kernel = kernel;
    }

    /** The name on the command line ({@code --interpolation}). */
    public String cliName() {
        return cliName;
    }

    /** The name in the window. */
    public String displayName() {
        return displayName;
    }

    /** The cubic kernel, or null for nearest and trilinear. */
    public CubicKernel kernel() {
        return kernel;
    }

    /** The filter named {@code name} on the command line, or null. */
    public static Interpolation byCliName(String name) {
        for (Interpolation i : values()) {
            if (i.cliName.equals(name)) {
                return i;
            }
        }
        return null;
    }

    /** The command-line names, comma separated, for messages and help. */
    public static String cliNames() {
        StringBuilder b = new StringBuilder();
        for (Interpolation i : values()) {
            b.append(b.length() > 0 ? ", " : "").append(i.cliName);
        }
        return b.toString();
    }
}
