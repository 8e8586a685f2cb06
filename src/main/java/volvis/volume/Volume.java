package volvis.volume;

import java.util.Objects;

/**
 * A scalar field on a regular grid: voxel (i, j, k) sits at world position
 * origin + D (i sx, j sy, k sz) ({@link Grid}; D is the identity for most files), and
 * {@link #values()} holds the samples x fastest, then y, then z. Sampling, extents and block
 * bounds work in the grid's own frame ({@link Grid#localFromWorld}), where the grid is axis aligned;
 * the renderer brings its rays into that frame.
 *
 * <p>Values that are not finite (NaN, ±infinity: masked or failed cells of a simulation) are replaced
 * on construction, in the given array, by the smallest finite value (0 if there is none), so that no
 * minimum, maximum, histogram, gradient or block bound sees them and they draw as the field's
 * background; {@link #nonFiniteCount()} says how many there were.
 *
 * <p>Storage: one {@code float} per voxel (4 bytes), whatever the file's type. A single flat array
 * samples fast (one code path, no per-type dispatch in the ray caster's inner loop) and holds every
 * type exactly (byte, short, ushort and float values are all representable; int values beyond 2^24
 * lose their lowest bits). A 512^3 volume costs 512 MB, which leaves room for gradients in a 4 GB heap.
 *
 * <p>Sampling is offered in voxel coordinates (the hot path of the renderer) and in world
 * coordinates. The volume is defined on [0, n - 1] along each axis; outside it a sample is 0.
 */
public final class Volume {
    private final String name;
    private final DataType type;
    private final int nx;
    private final int ny;
    private final int nz;
    private final double sx;
    private final double sy;
    private final double sz;
    private final double ox;
    private final double oy;
    private final double oz;
    private final float[] values;
    private final Grid grid;
    private final long nonFinite;
    private final float min;
    private final float max;
    // strides to the +1 neighbour along each axis; 0 along an axis of size 1
    private final int dx1;
    private final int dy1;
    private final int dz1;
    private final int ixMax;
    private final int iyMax;
    private final int izMax;
    private final float xMax;
    private final float yMax;
    private final float zMax;
    private volatile Histogram histogram;
    private volatile BlockBounds blockBounds;
    /** Built on first use, one per {@link CubicKernel} (by ordinal). */
    private final TricubicVolume[] tricubic = new TricubicVolume[CubicKernel.values().length];

    /**
     * @param dims    grid size (nx, ny, nz), each at least 1
     * @param spacing voxel size in world units, each positive
     * @param origin  world position of voxel (0, 0, 0)
     * @param values  nx ny nz samples, x fastest; the array is kept, not copied
     */
    public Volume(String name, DataType type, int[] dims, double[] spacing, double[] origin, float[] values) {
        this(name, type, Grid.of(dims, spacing, origin), values);
    }

    /** A volume on {@code grid}; {@code values} (nx ny nz samples, x fastest) are kept, not copied. */
    public Volume(String name, DataType type, Grid grid, float[] values) {
        this.name = Objects.requireNonNull(name);
        this.type = Objects.requireNonNull(type);
        this.grid = Objects.requireNonNull(grid);
        int[] dims = grid.dims();
        double[] spacing = grid.spacing();
        double[] origin = grid.origin();
        long n = grid.voxelCount();
        if (values.length != n) {
            throw new IllegalArgumentException("expected " + n + " values, got " + values.length);
        }
        this.nx = dims[0];
        this.ny = dims[1];
        this.nz = dims[2];
        this.sx = spacing[0];
        this.sy = spacing[1];
        this.sz = spacing[2];
        this.ox = origin[0];
        this.oy = origin[1];
        this.oz = origin[2];
        this.values = values;
        float lo = Float.POSITIVE_INFINITY;
        float hi = Float.NEGATIVE_INFINITY;
        long bad = 0;
        for (float v : values) {
            if (v < lo) {
                lo = v;
            }
            if (v > hi) {
                hi = v;
            }
            // NaN fails both comparisons above; infinities pass them, so both are counted here
            if (!Float.isFinite(v)) {
                bad++;
            }
        }
        if (bad > 0) {
            lo = Float.POSITIVE_INFINITY;
            hi = Float.NEGATIVE_INFINITY;
            for (float v : values) {
                if (Float.isFinite(v)) {
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
            }
            if (lo > hi) {
                lo = 0;
                hi = 0;
            }
            for (int i = 0; i < values.length; i++) {
                if (!Float.isFinite(values[i])) {
                    values[i] = lo;
                }
            }
        }
        this.nonFinite = bad;
        this.min = lo;
        this.max = hi;
        this.dx1 = nx > 1 ? 1 : 0;
        this.dy1 = ny > 1 ? nx : 0;
        this.dz1 = nz > 1 ? nx * ny : 0;
        this.ixMax = Math.max(0, nx - 2);
        this.iyMax = Math.max(0, ny - 2);
        this.izMax = Math.max(0, nz - 2);
        this.xMax = nx - 1;
        this.yMax = ny - 1;
        this.zMax = nz - 1;
    }

    public String name() {
        return name;
    }

    public DataType type() {
        return type;
    }

    public int nx() {
        return nx;
    }

    public int ny() {
        return ny;
    }

    public int nz() {
        return nz;
    }

    /** Where the volume sits in the world: dims, spacing, origin and direction. */
    public Grid grid() {
        return grid;
    }

    /** The direction cosines, row major (the identity for an axis-aligned grid). */
    public double[] direction() {
        return grid.direction();
    }

    /** How many samples were NaN or infinite in the data given (they now hold {@link #min()}). */
    public long nonFiniteCount() {
        return nonFinite;
    }

    public int[] dims() {
        return new int[] {nx, ny, nz};
    }

    public double[] spacing() {
        return new double[] {sx, sy, sz};
    }

    public double[] origin() {
        return new double[] {ox, oy, oz};
    }

    public long voxelCount() {
        return (long) nx * ny * nz;
    }

    /**
     * Why no view of this volume shows anything, or null: with two or three of its axes one voxel long it is a line
     * or a point, which has no area to draw, and the renderer draws its frames as background (a sheet, one such axis,
     * is drawn).
     */
    public String nothingToDraw() {
        int flat = (nx == 1 ? 1 : 0) + (ny == 1 ? 1 : 0) + (nz == 1 ? 1 : 0);
        if (flat < 2) {
            return null;
        }
        return String.format(java.util.Locale.ROOT, "%d x %d x %d voxels is %s, which has no area to draw: the image is empty"
                + " (a volume needs two or more voxels along at least two axes)", nx, ny, nz, flat == 3 ? "a single point" : "a line");
    }

    /** The samples, x fastest. Shared, not copied: callers must not write to it. */
    public float[] values() {
        return values;
    }

    public float min() {
        return min;
    }

    public float max() {
        return max;
    }

    /** World extent of the grid along each axis: (n - 1) times the spacing. */
    public double[] extent() {
        return new double[] {(nx - 1) * sx, (ny - 1) * sy, (nz - 1) * sz};
    }

    /** World position of the centre of the bounding box. */
    public double[] centre() {
        return grid.worldFromVoxel((nx - 1) / 2.0, (ny - 1) / 2.0, (nz - 1) / 2.0);
    }

    /** The centre of the bounding box in the grid's own frame ({@link Grid#localFromWorld}). */
    public double[] localCentre() {
        double[] e = extent();
        return new double[] {ox + e[0] / 2, oy + e[1] / 2, oz + e[2] / 2};
    }

    public int index(int i, int j, int k) {
        return i + nx * (j + ny * k);
    }

    public float voxel(int i, int j, int k) {
        return values[i + nx * (j + ny * k)];
    }

    /** Histogram over [min, max], built on first use. */
    public Histogram histogram() {
        Histogram h = histogram;
        if (h == null) {
            h = Histogram.of(values, min, max, Histogram.defaultBins(type, min, max));
            histogram = h;
        }
        return h;
    }

    /**
     * Per-block bounds on the samples, for empty-space skipping; built on first use (all cores) and
     * kept, as the values never change.
     */
    public BlockBounds blockBounds() {
        BlockBounds b = blockBounds;
        if (b == null) {
            synchronized (this) {
                b = blockBounds;
                if (b == null) {
                    b = BlockBounds.of(this);
                    blockBounds = b;
                }
            }
        }
        return b;
    }

    /**
     * The tricubic reconstruction of this volume with {@code kernel} (its coefficients and skipping
     * bounds), built on first use (all cores) and kept, as the values never change.
     */
    public TricubicVolume tricubic(CubicKernel kernel) {
        synchronized (tricubic) {
            TricubicVolume t = tricubic[kernel.ordinal()];
            if (t == null) {
                t = TricubicVolume.of(this, kernel);
                tricubic[kernel.ordinal()] = t;
            }
            return t;
        }
    }

    /** Nearest-neighbour sample at voxel coordinates (x, y, z); 0 outside [0, n - 1]. */
    public float sampleNearestVoxel(float x, float y, float z) {
        if (!contains(x, y, z)) {
            return 0f;
        }
        int i = (int) (x + 0.5f);
        int j = (int) (y + 0.5f);
        int k = (int) (z + 0.5f);
        return values[i + nx * (j + ny * k)];
    }

    /**
     * Trilinear sample at voxel coordinates (x, y, z): the eight voxels around the point weighted
     * by (1 - fx or fx)(1 - fy or fy)(1 - fz or fz), with f the fractional offsets. 0 outside
     * [0, n - 1]; a point on a far face is interpolated within the last cell.
     */
    public float sampleTrilinearVoxel(float x, float y, float z) {
        if (!contains(x, y, z)) {
            return 0f;
        }
        // clamped without branches: a far face is rare, and a branch first taken late deoptimises the caller
        int i = Math.min((int) x, ixMax);
        int j = Math.min((int) y, iyMax);
        int k = Math.min((int) z, izMax);
        return interpolate(i + nx * (j + ny * k), x - i, y - j, z - k);
    }

    /**
     * Finds the cell of a trilinear sample at voxel coordinates (x, y, z), as
     * {@link #sampleTrilinearVoxel} does, and writes it into {@code dest}; false (and {@code dest}
     * unchanged) outside [0, n − 1], where the sample is 0.
     */
    public boolean locate(float x, float y, float z, Cell dest) {
        if (!contains(x, y, z)) {
            return false;
        }
        int i = Math.min((int) x, ixMax);
        int j = Math.min((int) y, iyMax);
        int k = Math.min((int) z, izMax);
        dest.index = i + nx * (j + ny * k);
        dest.fx = x - i;
        dest.fy = y - j;
        dest.fz = z - k;
        return true;
    }

    /** True if the voxel-space point lies in [0, n − 1] on every axis: where {@link #locate} finds a cell. */
    public boolean contains(float x, float y, float z) {
        return x >= 0 && y >= 0 && z >= 0 && x <= xMax && y <= yMax && z <= zMax;
    }

    /** The trilinear sample in cell {@code c}: the same value {@link #sampleTrilinearVoxel} gives at its point. */
    public float interpolate(Cell c) {
        return interpolate(c.index, c.fx, c.fy, c.fz);
    }

    // kept small (well under the JIT's inlining limit for hot methods), so that it inlines into ray loops
    private float interpolate(int p, float fx, float fy, float fz) {
        float[] v = values;
        int x1 = dx1;
        int y1 = dy1;
        int z1 = dz1;
        float c00 = v[p] + fx * (v[p + x1] - v[p]);
        p += y1;
        float c10 = v[p] + fx * (v[p + x1] - v[p]);
        p += z1;
        float c11 = v[p] + fx * (v[p + x1] - v[p]);
        p -= y1;
        float c01 = v[p] + fx * (v[p + x1] - v[p]);
        float c0 = c00 + fy * (c10 - c00);
        float c1 = c01 + fy * (c11 - c01);
        return c0 + fz * (c1 - c0);
    }

    /** Nearest-neighbour sample at a world position; 0 outside the volume. */
    public float sampleNearest(double wx, double wy, double wz) {
        double[] p = grid.localFromWorld(new double[] {wx, wy, wz});
        return sampleNearestVoxel((float) ((p[0] - ox) / sx), (float) ((p[1] - oy) / sy), (float) ((p[2] - oz) / sz));
    }

    /** Trilinear sample at a world position; 0 outside the volume. */
    public float sampleTrilinear(double wx, double wy, double wz) {
        double[] p = grid.localFromWorld(new double[] {wx, wy, wz});
        return sampleTrilinearVoxel((float) ((p[0] - ox) / sx), (float) ((p[1] - oy) / sy), (float) ((p[2] - oz) / sz));
    }
}
