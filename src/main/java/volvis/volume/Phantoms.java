package volvis.volume;

import java.util.stream.IntStream;

/**
 * Test volumes computed from formulas, so that the project ships data it made itself:
 * a head phantom after Shepp and Logan (1974) in the 3D form of Kak and Slaney, with contrast raised
 * for display and a bright core, and the Marschner-Lobb signal (Marschner and Lobb 1994), the usual
 * test of reconstruction filters.
 */
public final class Phantoms {
    private Phantoms() {
    }

    /**
     * Ellipsoids of the head phantom: centre (x, y, z), semi-axes (a, b, c), rotation about z in
     * degrees, and the value each adds inside it. Positions in [-1, 1]^3. The additive values are the
     * "modified" high-contrast ones (skull 1, brain 0.2, ventricles 0), plus a dense core of 1.4 that
     * stands out in a maximum intensity projection.
     */
    private static final double[][] HEAD = {
        {0, 0, 0, 0.69, 0.92, 0.90, 0, 1.0},
        {0, 0, 0, 0.6624, 0.874, 0.88, 0, -0.8},
        {-0.22, 0, -0.25, 0.41, 0.16, 0.21, 108, -0.2},
        {0.22, 0, -0.25, 0.31, 0.11, 0.22, 72, -0.2},
        {0, 0.35, -0.25, 0.21, 0.25, 0.50, 0, 0.1},
        {0, 0.1, -0.25, 0.046, 0.046, 0.046, 0, 1.2},
        {-0.08, -0.65, -0.25, 0.046, 0.023, 0.02, 0, 0.1},
        {0.06, -0.65, -0.25, 0.046, 0.023, 0.02, 90, 0.1},
        {0.06, -0.105, 0.625, 0.056, 0.04, 0.1, 90, 0.2},
        {0, 0.1, 0.625, 0.056, 0.056, 0.1, 0, -0.2},
        {0, -0.1, 0.2, 0.12, 0.12, 0.12, 0, 0.9},
    };

    /**
     * The head phantom on an n^3 grid, values scaled by 1000 and stored as short. The phantom's
     * vertical axis (its z) runs along +y of the volume, so the default camera sees the head from the
     * front. Each ellipsoid's edge is smoothed over about two and a half voxels (a linear ramp of the normalised
     * radius), so that surfaces have gradients to shade instead of staircases.
     */
    public static Volume sheppLoganHead(int n) {
        float[] values = new float[n * n * n];
        double edge = 2.5 * 2.0 / Math.max(1, n - 1);
        IntStream.range(0, n).parallel().forEach(k -> {
            double py = -coordinate(k, n);
            for (int j = 0; j < n; j++) {
                double pz = coordinate(j, n);
                for (int i = 0; i < n; i++) {
                    double px = coordinate(i, n);
                    double f = 0;
                    for (double[] e : HEAD) {
                        double phi = Math.toRadians(e[6]);
                        double dx = px - e[0];
                        double dy = py - e[1];
                        double dz = pz - e[2];
                        double u = dx * Math.cos(phi) + dy * Math.sin(phi);
                        double w = -dx * Math.sin(phi) + dy * Math.cos(phi);
                        double q = Math.sqrt(u * u / (e[3] * e[3]) + w * w / (e[4] * e[4]) + dz * dz / (e[5] * e[5]));
                        // distance inside the surface, roughly, in phantom units
                        double inside = (1 - q) * Math.min(e[3], Math.min(e[4], e[5]));
                        double weight = Math.max(0, Math.min(1, 0.5 + inside / edge));
                        f += weight * e[7];
                    }
                    values[i + n * (j + n * k)] = Math.max(0, Math.round(1000 * f));
                }
            }
        });
        return new Volume("shepp-logan", DataType.SHORT, new int[] {n, n, n}, new double[] {1, 1, 1},
                new double[] {0, 0, 0}, values);
    }

    /**
     * The Marschner-Lobb signal on an n^3 grid over [-1, 1]^3:
     * ρ(x, y, z) = (1 − sin(πz/2) + α (1 + cos(2π f_M cos(π r / 2)))) / (2 (1 + α)), r = √(x² + y²),
     * with f_M = 6 and α = 0.25 as in the paper. Values in [0, 1], stored as float.
     */
    public static Volume marschnerLobb(int n) {
        float[] values = new float[n * n * n];
        IntStream.range(0, n).parallel().forEach(k -> {
            double z = coordinate(k, n);
            for (int j = 0; j < n; j++) {
                double y = coordinate(j, n);
                for (int i = 0; i < n; i++) {
                    values[i + n * (j + n * k)] = (float) marschnerLobb(coordinate(i, n), y, z);
                }
            }
        });
        return new Volume("marschner-lobb", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1},
                new double[] {0, 0, 0}, values);
    }

    /** The Marschner-Lobb frequency f_M and modulation α (Marschner and Lobb 1994, the usual values). */
    static final double ML_FM = 6;
    static final double ML_ALPHA = 0.25;

    /**
     * The Marschner-Lobb signal at (x, y, z) in [-1, 1]³ (Marschner and Lobb 1994, eq. 1, f_M = 6, α = 0.25):
     * ρ(x, y, z) = (1 − sin(πz/2) + α (1 + ρ_r(√(x² + y²)))) / (2 (1 + α)), ρ_r(r) = cos(2π f_M cos(πr/2)).
     */
    public static double marschnerLobb(double x, double y, double z) {
        double r = Math.sqrt(x * x + y * y);
        double rho = Math.cos(2 * Math.PI * ML_FM * Math.cos(Math.PI * r / 2));
        return (1 - Math.sin(Math.PI * z / 2) + ML_ALPHA * (1 + rho)) / (2 * (1 + ML_ALPHA));
    }

    /** The analytic gradient of {@link #marschnerLobb(double, double, double)} with respect to (x, y, z), into {@code dest}. */
    public static void marschnerLobbGradient(double x, double y, double z, double[] dest) {
        double r = Math.sqrt(x * x + y * y);
        double k = 1 / (2 * (1 + ML_ALPHA));
        // dρ_r/dr = sin(2π f_M cos(πr/2)) · 2π f_M · sin(πr/2) · π/2
        double dRho = Math.sin(2 * Math.PI * ML_FM * Math.cos(Math.PI * r / 2)) * Math.PI * Math.PI * ML_FM * Math.sin(Math.PI * r / 2);
        double radial = r > 0 ? k * ML_ALPHA * dRho / r : 0;
        dest[0] = radial * x;
        dest[1] = radial * y;
        dest[2] = -k * Math.PI / 2 * Math.cos(Math.PI * z / 2);
    }

    private static double coordinate(int i, int n) {
        return n > 1 ? -1 + 2.0 * i / (n - 1) : 0;
    }
}
