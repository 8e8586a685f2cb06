package volvis.volume;

import java.util.Arrays;
import java.util.Locale;

/**
 * A regular grid placed in the world: voxel (i, j, k) sits at
 * {@code worldFromVoxel(i, j, k) = origin + D (i sx, j sy, k sz)}, D the direction cosines, a
 * rotation (possibly with a reflection) stored row major: column a of D is the world direction of
 * grid axis a. This is the convention of VTK's image data ({@code Direction}), ITK's images and,
 * with the spacing folded in, of NIfTI's sform and NRRD's {@code space directions}.
 *
 * @param dims      grid size (nx, ny, nz), each at least 1
 * @param spacing   voxel size in world units along each grid axis, each positive and finite
 * @param origin    world position of voxel (0, 0, 0)
 * @param direction nine numbers, row major, orthonormal columns
 */
public record Grid(int[] dims, double[] spacing, double[] origin, double[] direction) {
    private static final double[] IDENTITY = {1, 0, 0, 0, 1, 0, 0, 0, 1};

    /** The identity direction cosines (axes along x, y, z), a new array each call. */
    public static double[] identity() {
        return IDENTITY.clone();
    }

    public Grid {
        if (dims.length != 3 || spacing.length != 3 || origin.length != 3 || direction.length != 9) {
            throw new IllegalArgumentException("dims, spacing and origin need three components, direction nine");
        }
        dims = dims.clone();
        spacing = spacing.clone();
        origin = origin.clone();
        direction = direction.clone();
        for (int a = 0; a < 3; a++) {
            if (dims[a] < 1) {
                throw new IllegalArgumentException("dimension " + (a + 1) + " must be positive: " + dims[a]);
            }
            if (!(spacing[a] > 0) || Double.isInfinite(spacing[a])) {
                throw new IllegalArgumentException("spacing " + (a + 1) + " must be positive: " + spacing[a]);
            }
            if (!Double.isFinite(origin[a])) {
                throw new IllegalArgumentException("origin " + (a + 1) + " must be finite: " + origin[a]);
            }
        }
        if (!isOrthonormal(direction)) {
            throw new IllegalArgumentException("direction columns must be orthonormal: " + Arrays.toString(direction));
        }
    }

    /** True if the nine numbers (row major) have orthonormal columns, to within 1e-4 in each dot product. */
    public static boolean isOrthonormal(double[] direction) {
        for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++) {
                double d = direction[0 + a] * direction[0 + b] + direction[3 + a] * direction[3 + b] + direction[6 + a] * direction[6 + b];
                if (!(Math.abs(d - (a == b ? 1 : 0)) < 1e-4)) {
                    return false;
                }
            }
        }
        return true;
    }

    /** An axis-aligned grid. */
    public static Grid of(int[] dims, double[] spacing, double[] origin) {
        return new Grid(dims, spacing, origin, IDENTITY);
    }

    /**
     * A grid from a world-from-index matrix (row major, 3 x 3, the spacing folded into its columns, as
     * NIfTI's sform and NRRD's space directions give it): the spacing is the length of each column
     * and the direction the columns made unit length. Columns that are not orthogonal (a sheared
     * grid, which a ray caster in voxel space cannot show without distortion) are made orthogonal by
     * Gram-Schmidt in axis order, keeping the first axis; {@link #isSheared} tells the caller.
     */
    public static Grid fromAffine(int[] dims, double[] linear, double[] origin) {
        double[][] col = new double[3][3];
        double[] spacing = new double[3];
        for (int a = 0; a < 3; a++) {
            for (int r = 0; r < 3; r++) {
                col[a][r] = linear[3 * r + a];
            }
            spacing[a] = norm(col[a]);
            if (!(spacing[a] > 0) || !Double.isFinite(spacing[a])) {
                throw new IllegalArgumentException("axis " + (a + 1) + " of the world-from-index matrix has length "
                        + spacing[a] + ": " + Arrays.toString(linear));
            }
        }
        double[][] u = new double[3][];
        for (int a = 0; a < 3; a++) {
            double[] v = col[a].clone();
            for (int b = 0; b < a; b++) {
                double d = dot(v, u[b]);
                for (int r = 0; r < 3; r++) {
                    v[r] -= d * u[b][r];
                }
            }
            double n = norm(v);
            if (!(n > 1e-9 * spacing[a])) {
                throw new IllegalArgumentException("the world-from-index matrix is singular: " + Arrays.toString(linear));
            }
            for (int r = 0; r < 3; r++) {
                v[r] /= n;
            }
            u[a] = v;
        }
        double[] d = new double[9];
        for (int a = 0; a < 3; a++) {
            for (int r = 0; r < 3; r++) {
                d[3 * r + a] = u[a][r];
            }
        }
        return new Grid(dims, spacing, origin, d);
    }

    /** True if the columns of {@code linear} (as for {@link #fromAffine}) are not orthogonal to within 1e-4. */
    public static boolean isSheared(double[] linear) {
        for (int a = 0; a < 3; a++) {
            for (int b = a + 1; b < 3; b++) {
                double d = 0;
                double na = 0;
                double nb = 0;
                for (int r = 0; r < 3; r++) {
                    d += linear[3 * r + a] * linear[3 * r + b];
                    na += linear[3 * r + a] * linear[3 * r + a];
                    nb += linear[3 * r + b] * linear[3 * r + b];
                }
                if (Math.abs(d) > 1e-4 * Math.sqrt(na * nb)) {
                    return true;
                }
            }
        }
        return false;
    }

    public int nx() {
        return dims[0];
    }

    public int ny() {
        return dims[1];
    }

    public int nz() {
        return dims[2];
    }

    /** nx ny nz, without overflow. */
    public long voxelCount() {
        return (long) dims[0] * dims[1] * dims[2];
    }

    @Override
    public int[] dims() {
        return dims.clone();
    }

    @Override
    public double[] spacing() {
        return spacing.clone();
    }

    @Override
    public double[] origin() {
        return origin.clone();
    }

    @Override
    public double[] direction() {
        return direction.clone();
    }

    public boolean isAxisAligned() {
        return Arrays.equals(direction, IDENTITY);
    }

    /** World position of voxel coordinates (i, j, k), which may be fractional. */
    public double[] worldFromVoxel(double i, double j, double k) {
        double x = i * spacing[0];
        double y = j * spacing[1];
        double z = k * spacing[2];
        return new double[] {
            origin[0] + direction[0] * x + direction[1] * y + direction[2] * z,
            origin[1] + direction[3] * x + direction[4] * y + direction[5] * z,
            origin[2] + direction[6] * x + direction[7] * y + direction[8] * z,
        };
    }

    /**
     * A world point in the grid's own frame: origin + Dᵀ (p − origin), the frame in which the grid is
     * axis aligned with voxel (i, j, k) at origin + (i sx, j sy, k sz). A rigid motion, so lengths,
     * angles and dot products are the same in both frames.
     */
    public double[] localFromWorld(double[] p) {
        double dx = p[0] - origin[0];
        double dy = p[1] - origin[1];
        double dz = p[2] - origin[2];
        return new double[] {
            origin[0] + direction[0] * dx + direction[3] * dy + direction[6] * dz,
            origin[1] + direction[1] * dx + direction[4] * dy + direction[7] * dz,
            origin[2] + direction[2] * dx + direction[5] * dy + direction[8] * dz,
        };
    }

    /** A world direction in the grid's own frame: Dᵀ v. */
    public double[] localFromWorldDirection(double[] v) {
        return new double[] {
            direction[0] * v[0] + direction[3] * v[1] + direction[6] * v[2],
            direction[1] * v[0] + direction[4] * v[1] + direction[7] * v[2],
            direction[2] * v[0] + direction[5] * v[1] + direction[8] * v[2],
        };
    }

    /** The eight corners of the grid's box in world coordinates; corner c has voxel i = (c & 1) (nx − 1), and so on. */
    public double[][] worldCorners() {
        double[][] c = new double[8][];
        for (int n = 0; n < 8; n++) {
            c[n] = worldFromVoxel((n & 1) != 0 ? dims[0] - 1 : 0, (n & 2) != 0 ? dims[1] - 1 : 0, (n & 4) != 0 ? dims[2] - 1 : 0);
        }
        return c;
    }

    /** The world-axis-aligned bounds of the box, {x0, x1, y0, y1, z0, z1}, as VTK's GetBounds gives them. */
    public double[] worldBounds() {
        double[] b = {Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (double[] p : worldCorners()) {
            for (int a = 0; a < 3; a++) {
                b[2 * a] = Math.min(b[2 * a], p[a]);
                b[2 * a + 1] = Math.max(b[2 * a + 1], p[a]);
            }
        }
        return b;
    }

    /** The diagonal of {@link #worldBounds}: the size VTK frames a volume by. */
    public double worldDiagonal() {
        double[] b = worldBounds();
        double dx = b[1] - b[0];
        double dy = b[3] - b[2];
        double dz = b[5] - b[4];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * True if {@code o} has the same dims and, to within a relative 1e-6 of the spacing, the same
     * spacing, origin and direction: the test that the steps of a series share one grid.
     */
    public boolean sameAs(Grid o) {
        if (!Arrays.equals(dims, o.dims)) {
            return false;
        }
        double tol = 1e-6 * Math.max(spacing[0], Math.max(spacing[1], spacing[2]));
        for (int a = 0; a < 3; a++) {
            if (Math.abs(spacing[a] - o.spacing[a]) > tol || Math.abs(origin[a] - o.origin[a]) > tol * Math.max(1, dims[a])) {
                return false;
            }
        }
        for (int a = 0; a < 9; a++) {
            if (Math.abs(direction[a] - o.direction[a]) > 1e-6) {
                return false;
            }
        }
        return true;
    }

    /** "64 x 64 x 93, spacing 3.20000 3.20000 1.50000, origin 0 0 0" for messages (integers bare, others to six digits). */
    public String describe() {
        return String.format(Locale.ROOT, "%d x %d x %d, spacing %s, origin %s", dims[0], dims[1], dims[2],
                join(spacing), join(origin)) + (isAxisAligned() ? "" : ", direction " + join(direction));
    }

    private static String join(double[] v) {
        StringBuilder b = new StringBuilder();
        for (double d : v) {
            if (b.length() > 0) {
                b.append(' ');
            }
            b.append(d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : String.format(Locale.ROOT, "%.6g", d));
        }
        return b.toString();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Grid g && Arrays.equals(dims, g.dims) && Arrays.equals(spacing, g.spacing)
                && Arrays.equals(origin, g.origin) && Arrays.equals(direction, g.direction);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(dims) * 31 + Arrays.hashCode(origin);
    }

    @Override
    public String toString() {
        return describe();
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    private static double norm(double[] a) {
        return Math.sqrt(dot(a, a));
    }
}
