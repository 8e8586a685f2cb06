package volvis;

/** Row-major 3 x 3 matrices for tests that build oblique grids: rotations about the axes and their products. */
public final class TestMatrices {
    private TestMatrices() {
    }

    /** The rotation by {@code degrees} about x. */
    public static double[] rotationX(double degrees) {
        double c = Math.cos(Math.toRadians(degrees));
        double s = Math.sin(Math.toRadians(degrees));
        return new double[] {1, 0, 0, 0, c, -s, 0, s, c};
    }

    /** The rotation by {@code degrees} about y. */
    public static double[] rotationY(double degrees) {
        double c = Math.cos(Math.toRadians(degrees));
        double s = Math.sin(Math.toRadians(degrees));
        return new double[] {c, 0, s, 0, 1, 0, -s, 0, c};
    }

    /** The rotation by {@code degrees} about z. */
    public static double[] rotationZ(double degrees) {
        double c = Math.cos(Math.toRadians(degrees));
        double s = Math.sin(Math.toRadians(degrees));
        return new double[] {c, -s, 0, s, c, 0, 0, 0, 1};
    }

    /** The product {@code a} {@code b}. */
    public static double[] times(double[] a, double[] b) {
        double[] d = new double[9];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                for (int k = 0; k < 3; k++) {
                    d[3 * r + c] += a[3 * r + k] * b[3 * k + c];
                }
            }
        }
        return d;
    }
}
