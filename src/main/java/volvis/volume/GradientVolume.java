package volvis.volume;

import java.util.function.LongFunction;
import java.util.stream.IntStream;

/**
 * The gradient of a {@link Volume} by central differences (Levoy 1988, eq. 1):
 * ∇f(i, j, k) ≈ ( (f(i+1,j,k) − f(i−1,j,k)) / 2sx, (f(i,j+1,k) − f(i,j−1,k)) / 2sy, (f(i,j,k+1) − f(i,j,k−1)) / 2sz ),
 * in value units per world unit. At a border the one-sided difference is used instead, so that a
 * linear ramp has its exact slope everywhere.
 *
 * <p>Storage: the three components of each voxel are quantised to 16-bit integers against the largest
 * component magnitude in the volume, interleaved (x, y, z) per voxel, with a relative error under 2^-15 of
 * the largest component, far below what shading or a transfer function can show. Up to
 * {@link #WIDE_MAX_BYTES} (volumes of up to 22 M voxels, about 280³) and while the heap has twice the floats' size free,
 * the same integers are held as floats, 12 bytes per voxel, since a shaded sample then loads its 24
 * corner components without converting each; above, as shorts, 6 bytes per voxel. Both give the same
 * gradients bit for bit: every stored integer, and the difference of two, is exact in a float, and the
 * interpolation does the same float operations in the same order. Computed on all cores.
 *
 * <p>The quantisation cannot wrap, however steep the field: the differences are taken in double (a
 * difference of two floats may exceed the float range), the scale is the largest component over
 * 32767, and each quantised component saturates at ±32767 rather than wrapping to the other sign.
 * Components beyond {@link #MAX_COMPONENT} (which only differences of values near the float limits over
 * tiny spacings reach) are clamped to it, so that every stored gradient, its magnitude and
 * {@link #maxMagnitude()} are finite floats.
 */
public final class GradientVolume {
    private final Volume volume;
    /** The quantised components as shorts, or null when {@link #wide} holds them. */
    private final short[] components;
    /** The same integers as floats (see the class comment), or null when {@link #components} holds them. */
    private final float[] wide;
    private final float scale;
    private final float maxMagnitude;

    // offsets in components to the +1 neighbour along each axis; 0 along an axis of size 1
    private final int strideX;
    private final int strideY;
    private final int strideZ;

    private GradientVolume(Volume volume, short[] components, float[] wide, float scale, float maxMagnitude) {
        this.volume = volume;
        this.components = components;
        this.wide = wide;
        this.scale = scale;
        this.maxMagnitude = maxMagnitude;
        this.strideX = volume.nx() > 1 ? 3 : 0;
        this.strideY = volume.ny() > 1 ? 3 * volume.nx() : 0;
        this.strideZ = volume.nz() > 1 ? 3 * volume.nx() * volume.ny() : 0;
    }

    private volatile float[] blockMaxMagnitude;
    private volatile byte[] cellLevels;
    /** {@link #cellLevels} once the heap had no room for them. */
    private static final byte[] NO_LEVELS = new byte[0];

    /**
     * The fractions of a block's bound the cell levels stand for: the floats 2^e (1 + t / 16) (t = 0..15, the
     * top four bits of the mantissa) from about 2^-16 up to 1 (level 255), so that a level is the float's bit
     * pattern shifted, found without a logarithm.
     */
    private static final float[] FRACTION = new float[256];
    /** Bits of a float below the four mantissa bits a level keeps. */
    private static final int LEVEL_SHIFT = 19;
    private static final int TOP_LEVEL = Float.floatToRawIntBits(1f) >> LEVEL_SHIFT;

    static {
        for (int q = 0; q < 256; q++) {
            FRACTION[q] = Float.intBitsToFloat((TOP_LEVEL - 255 + q) << LEVEL_SHIFT);
        }
    }

    /** The largest component magnitude stored: magnitudes up to √3 times this stay below Float.MAX_VALUE. */
    public static final double MAX_COMPONENT = Float.MAX_VALUE / 2.0;

    private static void checkCancelled(Thread caller) {
        if (caller.isInterrupted()) {
            throw new java.util.concurrent.CancellationException("gradient computation cancelled");
        }
    }

    /** Bytes per voxel of the components held as shorts. */
    public static final int BYTES_PER_VOXEL = 6;
    /** Bytes per voxel of the components held as floats. */
    public static final int WIDE_BYTES_PER_VOXEL = 12;
    /** The most bytes the components take as floats; larger gradients are held as shorts (see the class comment). */
    public static final long WIDE_MAX_BYTES = 256L << 20;

    /**
     * Whether the components of {@code n} voxels are held as floats: at most {@link #WIDE_MAX_BYTES}, and twice
     * the floats' size free, both in {@code free} bytes (the heap as it is now, {@link MemoryBudget#available()}:
     * so that asking never collects the heap, which {@link MemoryBudget#refusal(long)} does before it refuses)
     * and by {@code refusal} (so that floats do not take the room a short gradient would leave).
     */
    static boolean wide(long n, long free, LongFunction<String> refusal) {
        long room = 2 * WIDE_BYTES_PER_VOXEL * n;
        return bytesPerVoxel(n) == WIDE_BYTES_PER_VOXEL && room <= free && refusal.apply(room) == null;
    }

    /** Bytes per voxel of the gradient of {@code n} voxels, as {@link #of(Volume)} would hold it with room in the heap. */
    public static int bytesPerVoxel(long n) {
        return WIDE_BYTES_PER_VOXEL * n <= WIDE_MAX_BYTES ? WIDE_BYTES_PER_VOXEL : BYTES_PER_VOXEL;
    }

    /** Bytes per voxel this gradient holds: {@link #WIDE_BYTES_PER_VOXEL} or {@link #BYTES_PER_VOXEL}. */
    public int bytesPerVoxel() {
        return wide != null ? WIDE_BYTES_PER_VOXEL : BYTES_PER_VOXEL;
    }

    /**
     * Throws, before anything is allocated, if the gradient of {@code n} voxels cannot be held: more
     * components than one array takes ({@link IllegalArgumentException}), or more bytes than the heap has
     * free by {@code refusal} ({@link NotEnoughMemoryException}; {@link MemoryBudget#refusal(long)} in the product).
     */
    static void checkFits(long n, LongFunction<String> refusal) {
        if (3 * n > MemoryBudget.MAX_ARRAY_LENGTH) {
            throw new IllegalArgumentException("volume too large for a gradient: " + n + " voxels");
        }
        String refused = refusal.apply(BYTES_PER_VOXEL * n);
        if (refused != null) {
            throw new NotEnoughMemoryException("the gradient " + refused);
        }
    }

    /** The failure of an allocation of {@code n} voxels' components that {@link #checkFits} let through. */
    static NotEnoughMemoryException noContiguousBlock(long n) {
        return new NotEnoughMemoryException("the gradient needs " + MemoryBudget.formatBytes(BYTES_PER_VOXEL * n)
                + ", more than the heap can give in one block (raise -Xmx)");
    }

    /**
     * Computes the gradient of {@code v} on all cores. Throws if the heap cannot hold it, and
     * {@link java.util.concurrent.CancellationException} if the calling thread is interrupted meanwhile
     * (a cancelled load stops here too, not only between its stages).
     */
    public static GradientVolume of(Volume v) {
        return of(v, null);
    }

    /**
     * {@link #of(Volume)}, telling {@code progress} (if not null; called from the worker threads, so it must
     * be thread-safe) the fraction done, 0 to 1, after each slice of each of the two passes.
     */
    public static GradientVolume of(Volume v, java.util.function.DoubleConsumer progress) {
        return of(v, progress, MemoryBudget::refusal);
    }

    /** {@link #of(Volume, java.util.function.DoubleConsumer)} with the heap's room judged by {@code refusal}. */
    static GradientVolume of(Volume v, java.util.function.DoubleConsumer progress, LongFunction<String> refusal) {
        Thread caller = Thread.currentThread();
        java.util.concurrent.atomic.AtomicInteger slicesDone = new java.util.concurrent.atomic.AtomicInteger();
        long n = v.voxelCount();
        checkFits(n, refusal);
        final int nx = v.nx();
        final int ny = v.ny();
        final int nz = v.nz();
        // pass 1: the largest component magnitude, for the quantisation scale
        double maxComponent = IntStream.range(0, nz).parallel()
                .mapToDouble(k -> {
                    checkCancelled(caller);
                    Rows r = new Rows(v);
                    double m = 0;
                    for (int j = 0; j < ny; j++) {
                        r.compute(j, k);
                        for (int i = 0; i < nx; i++) {
                            m = Math.max(m, Math.max(Math.abs(r.gx[i]), Math.max(Math.abs(r.gy[i]), Math.abs(r.gz[i]))));
                        }
                    }
                    if (progress != null) {
                        progress.accept(slicesDone.incrementAndGet() / (2.0 * nz));
                    }
                    return m;
                }).max().orElse(0);
        maxComponent = Math.min(maxComponent, MAX_COMPONENT);
        float scale = maxComponent > 0 ? (float) (maxComponent / Short.MAX_VALUE) : 1f;
        double inv = 1.0 / scale;
        float[] asFloats = null;
        if (wide(n, MemoryBudget.available(), refusal)) {
            try {
                asFloats = new float[(int) (3 * n)];
            } catch (OutOfMemoryError e) {
                // no block that large after all: shorts, in half the room
                asFloats = null;
            }
        }
        final float[] floats = asFloats;
        final short[] comps;
        try {
            comps = floats == null ? new short[(int) (3 * n)] : null;
        } catch (OutOfMemoryError e) {
            // free bytes were counted above, but the heap may lack one contiguous block that large
            throw noContiguousBlock(n);
        }
        // pass 2: quantise, and the largest magnitude of the stored gradients
        double maxMag = IntStream.range(0, nz).parallel()
                .mapToDouble(k -> {
                    checkCancelled(caller);
                    Rows r = new Rows(v);
                    double m = 0;
                    for (int j = 0; j < ny; j++) {
                        r.compute(j, k);
                        int p = 3 * v.index(0, j, k);
                        for (int i = 0; i < nx; i++, p += 3) {
                            short qx = quantise(r.gx[i] * inv);
                            short qy = quantise(r.gy[i] * inv);
                            short qz = quantise(r.gz[i] * inv);
                            if (floats != null) {
                                floats[p] = qx;
                                floats[p + 1] = qy;
                                floats[p + 2] = qz;
                            } else {
                                comps[p] = qx;
                                comps[p + 1] = qy;
                                comps[p + 2] = qz;
                            }
                            m = Math.max(m, Math.sqrt((double) qx * qx + (double) qy * qy + (double) qz * qz));
                        }
                    }
                    if (progress != null) {
                        progress.accept(slicesDone.incrementAndGet() / (2.0 * nz));
                    }
                    return m;
                }).max().orElse(0);
        return new GradientVolume(v, comps, floats, scale, (float) (maxMag * scale));
    }

    /**
     * The central differences of the class comment (one-sided at a border, 0 along an axis of one
     * voxel), in double, for a whole row (j, k) at once, straight from the value array: per axis the
     * neighbours lo = max(0, c − 1) and hi = min(n − 1, c + 1), (f(hi) − f(lo)) / ((hi − lo) s). The y
     * and z neighbours and divisors are fixed per row.
     */
    static final class Rows {
        final double[] gx;
        final double[] gy;
        final double[] gz;
        private final float[] f;
        private final int nx;
        private final int ny;
        private final int nz;
        private final double sx;
        private final double sy;
        private final double sz;

        Rows(Volume v) {
            f = v.values();
            nx = v.nx();
            ny = v.ny();
            nz = v.nz();
            double[] s = v.spacing();
            sx = s[0];
            sy = s[1];
            sz = s[2];
            gx = new double[nx];
            gy = new double[nx];
            gz = new double[nx];
        }

        void compute(int j, int k) {
            int row = nx * (j + ny * k);
            if (nx < 2) {
                gx[0] = 0;
            } else {
                double d1 = sx;
                gx[0] = ((double) f[row + 1] - f[row]) / d1;
                double d2 = 2 * sx;
                for (int i = 1; i < nx - 1; i++) {
                    gx[i] = ((double) f[row + i + 1] - f[row + i - 1]) / d2;
                }
                gx[nx - 1] = ((double) f[row + nx - 1] - f[row + nx - 2]) / d1;
            }
            across(gy, ny, j, sy, nx, row);
            across(gz, nz, k, sz, nx * ny, row);
        }

        /** The difference along an axis of {@code n} samples at index {@code c}, {@code stride} values apart. */
        private void across(double[] out, int n, int c, double spacing, int stride, int row) {
            if (n < 2) {
                java.util.Arrays.fill(out, 0);
                return;
            }
            int lo = Math.max(0, c - 1);
            int hi = Math.min(n - 1, c + 1);
            double d = (hi - lo) * spacing;
            int a = row + (hi - c) * stride;
            int b = row + (lo - c) * stride;
            for (int i = 0; i < nx; i++) {
                out[i] = ((double) f[a + i] - f[b + i]) / d;
            }
        }
    }

    /** {@code q} rounded to the nearest integer and saturated to [−32767, 32767]: never wraps. */
    static short quantise(double q) {
        long r = Math.round(q);
        return (short) (r > Short.MAX_VALUE ? Short.MAX_VALUE : (r < -Short.MAX_VALUE ? -Short.MAX_VALUE : r));
    }

    public Volume volume() {
        return volume;
    }

    /** Largest gradient magnitude over all voxels. */
    public float maxMagnitude() {
        return maxMagnitude;
    }

    /**
     * For each block of {@link Volume#blockBounds()} (same layout, cells of 4³ voxels plus one on the
     * far side), an upper bound of the trilinearly interpolated gradient's magnitude at any point of
     * the block: the largest corner magnitude, since a norm is convex and the interpolation is a convex
     * combination of the corners, widened a little for float rounding. Built on first use, on all cores.
     * Lets the 2D transfer function pass over blocks it cannot see.
     */
    public float[] blockMaxMagnitude() {
        float[] m = blockMaxMagnitude;
        if (m == null) {
            synchronized (this) {
                m = blockMaxMagnitude;
                if (m == null) {
                    m = computeBlockMaxMagnitude();
                    blockMaxMagnitude = m;
                }
            }
        }
        return m;
    }

    /**
     * For each cell (indexed by its low corner's voxel index, as {@link Volume#locate} gives it; length the
     * voxel count), a level q such that {@link #cellBound}(b, q), with b the bound of the cell's block in
     * {@link #blockMaxMagnitude()} (the block of its low corner), is an upper bound of the interpolated
     * gradient's magnitude anywhere in the cell: the largest of its eight corners' magnitudes, widened for
     * rounding as the block's is, rounded up to the next level. A cell's corners lie in its block's voxels,
     * so level 255 (the block's bound) always holds. Built on first use, on all cores. Lets the 2D transfer
     * function pass over a sample before interpolating its gradient, as the block's bound does, but tighter;
     * null if the heap has no room for them.
     */
    public byte[] cellLevels() {
        return cellLevels(MemoryBudget::refusal);
    }

    /**
     * {@link #cellLevels()} with the heap's room for them (a byte a voxel) judged by {@code refusal}: null if
     * it refuses, and from then on (the levels only save time; without them the blocks' bounds serve).
     */
    public byte[] cellLevels(LongFunction<String> refusal) {
        byte[] m = cellLevels;
        if (m == null) {
            synchronized (this) {
                m = cellLevels;
                if (m == null) {
                    m = refusal.apply(volume.voxelCount()) == null ? computeCellLevels(blockMaxMagnitude()) : NO_LEVELS;
                    cellLevels = m;
                }
            }
        }
        return m == NO_LEVELS ? null : m;
    }

    /** The bound of a cell at {@code level} ({@link #cellLevels}) in a block bounded by {@code blockBound}. */
    public static float cellBound(float blockBound, byte level) {
        return blockBound * FRACTION[level & 0xFF];
    }

    /** The smallest level q with {@code cellBound(blockBound, q) >= widened}; {@code widened <= blockBound}. */
    static int level(float widened, float blockBound) {
        // the ends first: a cell as steep as its block (an empty block's cells too, both the least bound), and
        // a cell far below its block's bound (no gradient), whose ratio could be a subnormal float, slow to divide
        if (widened >= blockBound) {
            return 255;
        }
        if (widened <= blockBound * FRACTION[0]) {
            return 0;
        }
        // an estimate, the ratio's bit pattern rounded up to a level (monotone in the float), then the levels
        // checked as the renderer computes them: the ratio's own rounding can put the estimate a level off
        int bits = Float.floatToRawIntBits(widened / blockBound);
        int q = Math.max(0, Math.min(255, ((bits + (1 << LEVEL_SHIFT) - 1) >> LEVEL_SHIFT) - (TOP_LEVEL - 255)));
        while (q < 255 && blockBound * FRACTION[q] < widened) {
            q++;
        }
        while (q > 0 && blockBound * FRACTION[q - 1] >= widened) {
            q--;
        }
        return q;
    }

    /**
     * A largest corner magnitude widened for the rounding of the interpolated magnitude: the block bounds and
     * the cell levels share it, so that a cell's widened maximum never exceeds its block's bound.
     */
    private static float widened(float largest) {
        return largest * (1 + 1e-5f) + Float.MIN_NORMAL;
    }

    private byte[] computeCellLevels(float[] blocks) {
        final Volume v = volume;
        final int nx = v.nx();
        final int ny = v.ny();
        final int nz = v.nz();
        final int bx = BlockBounds.blocks(nx);
        final int by = BlockBounds.blocks(ny);
        final int shift = BlockBounds.SHIFT;
        final byte[] out = new byte[nx * ny * nz];
        final int cz = Math.max(1, nz - 1);
        final int cy = Math.max(1, ny - 1);
        final int cx = Math.max(1, nx - 1);
        // runs of slices, a few per core, each walked in order so that a slice's magnitudes serve both cells it bounds
        final int runs = Math.min(cz, 4 * Runtime.getRuntime().availableProcessors());
        final int slice = nx * ny;
        IntStream.range(0, runs).parallel().forEach(r -> {
            int kFrom = (int) ((long) cz * r / runs);
            int kTo = (int) ((long) cz * (r + 1) / runs);
            float[] lower = magnitudesOf(kFrom, new float[slice]);
            float[] upper = new float[slice];
            float[] col = new float[slice];
            for (int k = kFrom; k < kTo; k++) {
                // the largest magnitude of each (i, j) column over the cell's two slices, then over its 2 x 2 in (i, j)
                magnitudesOf(Math.min(k + 1, nz - 1), upper);
                for (int p = 0; p < slice; p++) {
                    col[p] = Math.max(lower[p], upper[p]);
                }
                for (int j = 0; j < cy; j++) {
                    int j1 = Math.min(j + 1, ny - 1);
                    int blockRow = bx * ((j >> shift) + by * (k >> shift));
                    for (int i = 0; i < cx; i++) {
                        int i1 = Math.min(i + 1, nx - 1);
                        float m = Math.max(Math.max(col[i + nx * j], col[i1 + nx * j]), Math.max(col[i + nx * j1], col[i1 + nx * j1]));
                        float widened = widened(m);
                        out[i + nx * (j + ny * k)] = (byte) level(widened, blocks[(i >> shift) + blockRow]);
                    }
                }
                float[] t = lower;
                lower = upper;
                upper = t;
            }
        });
        return out;
    }

    /** The magnitude of every voxel of slice {@code k} ({@link #magnitudeAt}), into {@code dest}; returns it. */
    private float[] magnitudesOf(int k, float[] dest) {
        int p0 = dest.length * k;
        for (int p = 0; p < dest.length; p++) {
            dest[p] = magnitudeAt(p0 + p);
        }
        return dest;
    }

    private float[] computeBlockMaxMagnitude() {
        final Volume v = volume;
        final int nx = v.nx();
        final int ny = v.ny();
        final int nz = v.nz();
        final int bx = BlockBounds.blocks(nx);
        final int by = BlockBounds.blocks(ny);
        final int bz = BlockBounds.blocks(nz);
        final int size = BlockBounds.SIZE;
        final int shift = BlockBounds.SHIFT;
        final float[] out = new float[bx * by * bz];
        final int slice = nx * ny;
        IntStream.range(0, bz).parallel().forEach(kb -> {
            int k0 = kb << shift;
            int k1 = Math.min(nz - 1, k0 + size);
            // the largest magnitude of each (i, j) column over the blocks' slices, each voxel's magnitude found once
            float[] col = magnitudesOf(k0, new float[slice]);
            float[] next = new float[slice];
            for (int k = k0 + 1; k <= k1; k++) {
                magnitudesOf(k, next);
                for (int p = 0; p < slice; p++) {
                    col[p] = Math.max(col[p], next[p]);
                }
            }
            for (int jb = 0; jb < by; jb++) {
                int j0 = jb << shift;
                int j1 = Math.min(ny - 1, j0 + size);
                for (int ib = 0; ib < bx; ib++) {
                    int i0 = ib << shift;
                    int i1 = Math.min(nx - 1, i0 + size);
                    float mx = 0f;
                    for (int j = j0; j <= j1; j++) {
                        for (int i = i0; i <= i1; i++) {
                            mx = Math.max(mx, col[i + nx * j]);
                        }
                    }
                    out[ib + bx * (jb + by * kb)] = widened(mx);
                }
            }
        });
        return out;
    }

    /** The gradient at voxel (i, j, k), written into {@code dest} (length 3). */
    public void voxelGradient(int i, int j, int k, float[] dest) {
        int p = 3 * volume.index(i, j, k);
        dest[0] = component(p) * scale;
        dest[1] = component(p + 1) * scale;
        dest[2] = component(p + 2) * scale;
    }

    /** Stored component {@code p} (3 per voxel), as a float: exact either way. */
    private float component(int p) {
        return wide != null ? wide[p] : components[p];
    }

    /** The gradient magnitude at voxel (i, j, k). */
    public float voxelMagnitude(int i, int j, int k) {
        return magnitudeAt(volume.index(i, j, k));
    }

    /** Gradient magnitude at flat voxel index {@code index}. */
    public float magnitudeAt(int index) {
        int p = 3 * index;
        float x = component(p);
        float y = component(p + 1);
        float z = component(p + 2);
        return (float) Math.sqrt(x * x + y * y + z * z) * scale;
    }

    /**
     * The trilinearly interpolated gradient at voxel coordinates (x, y, z), written into {@code dest};
     * zero outside the volume.
     */
    public void sampleTrilinearVoxel(float x, float y, float z, float[] dest) {
        Volume v = volume;
        int nx = v.nx();
        int ny = v.ny();
        int nz = v.nz();
        if (!(x >= 0 && y >= 0 && z >= 0 && x <= nx - 1 && y <= ny - 1 && z <= nz - 1)) {
            dest[0] = 0f;
            dest[1] = 0f;
            dest[2] = 0f;
            return;
        }
        int i = Math.min((int) x, Math.max(0, nx - 2));
        int j = Math.min((int) y, Math.max(0, ny - 2));
        int k = Math.min((int) z, Math.max(0, nz - 2));
        interpolate(i + nx * (j + ny * k), x - i, y - j, z - k, dest);
    }

    /**
     * The trilinearly interpolated gradient in cell {@code c} (found by {@link Volume#locate} on this
     * gradient's volume), written into {@code dest}: what {@link #sampleTrilinearVoxel} gives at its point.
     */
    public void interpolate(Cell c, float[] dest) {
        interpolate(c.index, c.fx, c.fy, c.fz, dest);
    }

    // kept small (under the JIT's inlining limit for hot methods), so that it inlines into ray loops
    private void interpolate(int voxel, float fx, float fy, float fz, float[] dest) {
        if (wide != null) {
            interpolateWide(voxel, fx, fy, fz, dest);
            return;
        }
        short[] g = components;
        int x1 = strideX;
        int y1 = strideY;
        int z1 = strideZ;
        float w00 = (1 - fy) * (1 - fz);
        float w10 = fy * (1 - fz);
        float w01 = (1 - fy) * fz;
        float w11 = fy * fz;
        for (int c = 0, q = 3 * voxel; c < 3; c++, q++) {
            // along x first, then the four edges weighted in (y, z)
            float e00 = g[q] + fx * (g[q + x1] - g[q]);
            float e10 = g[q + y1] + fx * (g[q + y1 + x1] - g[q + y1]);
            float e01 = g[q + z1] + fx * (g[q + z1 + x1] - g[q + z1]);
            float e11 = g[q + y1 + z1] + fx * (g[q + y1 + z1 + x1] - g[q + y1 + z1]);
            dest[c] = scale * (w00 * e00 + w10 * e10 + w01 * e01 + w11 * e11);
        }
    }

    /** {@link #interpolate(int, float, float, float, float[])} from the floats: the same operations in the same order. */
    private void interpolateWide(int voxel, float fx, float fy, float fz, float[] dest) {
        float[] g = wide;
        int x1 = strideX;
        int y1 = strideY;
        int z1 = strideZ;
        float w00 = (1 - fy) * (1 - fz);
        float w10 = fy * (1 - fz);
        float w01 = (1 - fy) * fz;
        float w11 = fy * fz;
        for (int c = 0, q = 3 * voxel; c < 3; c++, q++) {
            float e00 = g[q] + fx * (g[q + x1] - g[q]);
            float e10 = g[q + y1] + fx * (g[q + y1 + x1] - g[q + y1]);
            float e01 = g[q + z1] + fx * (g[q + z1 + x1] - g[q + z1]);
            float e11 = g[q + y1 + z1] + fx * (g[q + y1 + z1 + x1] - g[q + y1 + z1]);
            dest[c] = scale * (w00 * e00 + w10 * e10 + w01 * e01 + w11 * e11);
        }
    }

    /** Nearest-voxel gradient at voxel coordinates (x, y, z), written into {@code dest}; zero outside. */
    public void sampleNearestVoxel(float x, float y, float z, float[] dest) {
        Volume v = volume;
        if (!(x >= 0 && y >= 0 && z >= 0 && x <= v.nx() - 1 && y <= v.ny() - 1 && z <= v.nz() - 1)) {
            dest[0] = 0f;
            dest[1] = 0f;
            dest[2] = 0f;
            return;
        }
        voxelGradient((int) (x + 0.5f), (int) (y + 0.5f), (int) (z + 0.5f), dest);
    }
}
