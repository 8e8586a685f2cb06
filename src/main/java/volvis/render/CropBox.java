package volvis.render;

/**
 * An axis-aligned crop box as fractions of the volume along each of its grid axes: [x0, x1] on the first
 * axis and so on, 0 the first voxel plane and 1 the last, so voxel coordinate x0 · (nx − 1) and so on.
 * Fractions, not voxel indices or world units, so that a box means the same part of any volume and of
 * every time step and resolution of one; what lies outside is not drawn, in every mode.
 */
public record CropBox(double x0, double x1, double y0, double y1, double z0, double z1) {
    /** The whole volume: no cropping. */
    public static final CropBox FULL = new CropBox(0, 1, 0, 1, 0, 1);

    public CropBox {
        check("x", x0, x1);
        check("y", y0, y1);
        check("z", z0, z1);
    }

    private static void check(String axis, double lo, double hi) {
        if (!(lo >= 0 && hi <= 1 && lo < hi)) {
            throw new IllegalArgumentException("the crop box's " + axis + " range must satisfy 0 <= " + axis + "0 < " + axis
                    + "1 <= 1: " + lo + ", " + hi);
        }
    }

    /** The lower fraction on axis {@code a} (0, 1, 2). */
    public double lo(int a) {
        return a == 0 ? x0 : a == 1 ? y0 : z0;
    }

    /** The upper fraction on axis {@code a} (0, 1, 2). */
    public double hi(int a) {
        return a == 0 ? x1 : a == 1 ? y1 : z1;
    }

    /** True if this box crops nothing. */
    public boolean isFull() {
        return equals(FULL);
    }
}
