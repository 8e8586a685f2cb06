package volvis.volume;

import java.util.stream.IntStream;

/**
 * Bounds on every value a sample can take inside each block of cells, the structure behind exact
 * empty-space skipping. The grid of cells (cell (i, j, k) spans voxels i..i+1, j..j+1, k..k+1) is cut
 * into blocks of {@link #SIZE}³ cells; block (bx, by, bz) holds cells bx·B .. bx·B + B − 1 on each axis,
 * and so its bounds range over voxels bx·B .. bx·B + B: one voxel past the block on the far side, the
 * footprint of a trilinear sample (pbrt-v4's majorant grid widens its bounds the same way). A
 * nearest-neighbour sample in the cell reads one of the cell's corners, so the same bounds hold for it.
 *
 * <p>A sample's cell is the one {@link Volume#sampleTrilinearVoxel} uses: (⌊x⌋, ⌊y⌋, ⌊z⌋) clamped to
 * n − 2 (0 on a flat axis); its block is the cell index shifted right by {@link #SHIFT}. The bounds are widened by a few float ulps of the block's magnitude,
 * so that they also hold for the rounded result of the float interpolation, not only for its exact
 * value (a constant block needs no widening: its samples are exact), so that
 * {@code lo[b] <= sample <= hi[b]} for every sample whose cell lies in block b.
 *
 * <p>Built once per volume ({@link Volume#blockBounds}), since the values never change; a transfer
 * function change only re-derives which blocks are empty from these bounds. For MIP the upper bounds
 * also come as a pyramid of coarser boxes ({@link #upper(int)}), so that a ray passes over a large
 * region below its maximum in one step. Memory: two floats per block and the pyramid's 1/7 more upper
 * bounds, (8 + 4/7) / 64 ≈ 0.13 bytes per voxel.
 */
public final class BlockBounds {
    /** log2 of the block edge in cells. */
    public static final int SHIFT = 2;
    /** Block edge in cells. */
    public static final int SIZE = 1 << SHIFT;

    private final int bx;
    private final int by;
    private final int bz;
    private final float[] lo;
    private final float[] hi;
    /** upper[l] bounds aligned boxes of 2^l blocks per axis; upper[0] is {@link #hi}. */
    private final float[][] upper;
    private final int[] levelX;
    private final int[] levelY;
    /** Made on first use ({@link #negatedLowerPyramid}, {@link #magnitudePyramid}); a race only builds one twice. */
    private volatile float[][] negatedLower;
    private volatile float[][] magnitude;

    private BlockBounds(int bx, int by, int bz, float[] lo, float[] hi) {
        this.bx = bx;
        this.by = by;
        this.bz = bz;
        this.lo = lo;
        this.hi = hi;
        // coarser levels until one box covers the grid
        int levels = 1;
        while ((Math.max(bx, Math.max(by, bz)) - 1) >> (levels - 1) > 0) {
            levels++;
        }
        levelX = new int[levels];
        levelY = new int[levels];
        int nx = bx;
        int ny = by;
        for (int l = 0; l < levels; l++) {
            levelX[l] = nx;
            levelY[l] = ny;
            nx = (nx + 1) >> 1;
            ny = (ny + 1) >> 1;
        }
        upper = maxPyramid(hi);
    }

    /**
     * Level 0 is {@code base} (one value per block); entry (i, j, k) of level l is the largest of the
     * level below over its aligned 2 x 2 x 2 boxes (fewer at the far faces).
     */
    private float[][] maxPyramid(float[] base) {
        int levels = levelX.length;
        float[][] p = new float[levels][];
        p[0] = base;
        int nx = bx;
        int ny = by;
        int nz = bz;
        for (int l = 1; l < levels; l++) {
            int mx = (nx + 1) >> 1;
            int my = (ny + 1) >> 1;
            int mz = (nz + 1) >> 1;
            float[] fine = p[l - 1];
            float[] coarse = new float[mx * my * mz];
            java.util.Arrays.fill(coarse, Float.NEGATIVE_INFINITY);
            for (int k = 0; k < nz; k++) {
                for (int j = 0; j < ny; j++) {
                    for (int i = 0; i < nx; i++) {
                        int c = (i >> 1) + mx * ((j >> 1) + my * (k >> 1));
                        coarse[c] = Math.max(coarse[c], fine[i + nx * (j + ny * k)]);
                    }
                }
            }
            p[l] = coarse;
            nx = mx;
            ny = my;
            nz = mz;
        }
        return p;
    }

    /** Computes the bounds of {@code v}, on all cores. */
    static BlockBounds of(Volume v) {
        final int nx = v.nx();
        final int ny = v.ny();
        final int nz = v.nz();
        final float[] values = v.values();
        return scan(nx, ny, nz, (lo, hi, b, i0, i1, j0, j1, k0, k1) -> {
            // the trilinear footprint: the cells' voxels, one past the last cell on the far side
            float[] range = minMax(values, nx, nx * ny, i0, Math.min(nx - 1, i1 + 1), j0, Math.min(ny - 1, j1 + 1),
                    k0, Math.min(nz - 1, k1 + 1));
            float mn = range[0];
            float mx = range[1];
            float slack = slack(mn, mx);
            lo[b] = lowered(mn, slack);
            hi[b] = raised(mx, slack);
        });
    }

    /**
     * The float interpolation's rounding error is a few ulps of the largest magnitude involved; a constant
     * range interpolates exactly (a + f·0 = a), so it needs none, which lets MIP pass over a uniform
     * background at the background's value.
     */
    private static float slack(float mn, float mx) {
        return mn == mx ? 0f : 16 * Math.ulp(Math.max(Math.abs(mn), Math.abs(mx)));
    }

    /** A range's least value lowered by {@code slack}: kept finite, as the widening may pass the float range near its limits. */
    private static float lowered(float mn, float slack) {
        return Math.max(mn - slack, -Float.MAX_VALUE);
    }

    /** A range's largest value raised by {@code slack}, kept finite. */
    private static float raised(float mx, float slack) {
        return Math.min(mx + slack, Float.MAX_VALUE);
    }

    /** Which cells may show, judged by {@link #cellMasks} from a cell's bounds. */
    public interface CellFilter {
        /**
         * True if a sample in cell {@code cell} (the flat index of its low corner voxel), of block {@code block},
         * whose value lies in [lo, hi], may show.
         */
        boolean mayShow(float lo, float hi, int block, int cell);
    }

    /** The bit of a cell (i, j, k) in its block's {@link #cellMasks cell mask}. */
    public static int cellBit(int i, int j, int k) {
        return (i & (SIZE - 1)) | (j & (SIZE - 1)) << SHIFT | (k & (SIZE - 1)) << (2 * SHIFT);
    }

    /**
     * Per block of {@code v}'s bounds, a mask of the block's cells that may show: bit {@link #cellBit}(i, j, k)
     * is set for cell (i, j, k) when {@code filter} says so of the cell's bounds, its eight corners' range
     * widened by its block's rounding slack (at least the cell's own: the ulp grows with the magnitude; none for
     * equal corners), so that every sample whose cell it is lies in them. Only the blocks
     * with {@code scan[b]} are judged (the others get 0: none of their cells shows). Cells past the grid's
     * get 0. On all cores; {@code filter} and {@code stop} are called from several threads. Throws
     * {@link java.util.concurrent.CancellationException} once {@code stop} says so (asked a row of blocks at a time).
     */
    public static long[] cellMasks(Volume v, boolean[] scan, CellFilter filter, java.util.function.BooleanSupplier stop) {
        final int nx = v.nx();
        final int ny = v.ny();
        final int nz = v.nz();
        final int bx = blocks(nx);
        final int by = blocks(ny);
        final int bz = blocks(nz);
        if (scan.length != bx * by * bz) {
            throw new IllegalArgumentException("expected " + bx * by * bz + " blocks, got " + scan.length);
        }
        final int cx = Math.max(0, nx - 2);
        final int cy = Math.max(0, ny - 2);
        final int cz = Math.max(0, nz - 2);
        // the +1 neighbours' offsets, 0 along a flat axis, as the trilinear sampler takes them
        final int sx = nx > 1 ? 1 : 0;
        final int sy = ny > 1 ? nx : 0;
        final int sz = nz > 1 ? nx * ny : 0;
        final float[] values = v.values();
        final float[] lo = v.blockBounds().lower();
        final float[] hi = v.blockBounds().upper();
        final long[] masks = new long[scan.length];
        IntStream.range(0, bz).parallel().forEach(kb -> {
            for (int jb = 0; jb < by; jb++) {
                if (stop.getAsBoolean()) {
                    throw new java.util.concurrent.CancellationException("cell masks: superseded");
                }
                for (int ib = 0; ib < bx; ib++) {
                    int b = ib + bx * (jb + by * kb);
                    if (!scan[b]) {
                        continue;
                    }
                    long mask = 0;
                    // the block's widening covers its cells' (the ulp grows with the magnitude), found once a block
                    float blockSlack = slack(lo[b], hi[b]);
                    int i0 = ib << SHIFT;
                    int i1 = Math.min(cx, i0 + SIZE - 1);
                    for (int k = kb << SHIFT; k <= Math.min(cz, (kb << SHIFT) + SIZE - 1); k++) {
                        for (int j = jb << SHIFT; j <= Math.min(cy, (jb << SHIFT) + SIZE - 1); j++) {
                            // along a row of cells, each face of four corners (x = f) is shared by the cells on
                            // either side: its range is found once, and a cell's is its two faces' (min and max
                            // are exact in any order, NaN included); on a flat x axis (sx = 0) both faces are one
                            int p = i0 + nx * (j + ny * k);
                            float lastMn = 0f;
                            float lastMx = 0f;
                            for (int f = 0; f <= i1 - i0 + 1; f++) {
                                int q = p + f * sx;
                                float a = values[q];
                                float c = values[q + sy];
                                float faceMn = Math.min(a, c);
                                float faceMx = Math.max(a, c);
                                a = values[q + sz];
                                c = values[q + sz + sy];
                                faceMn = Math.min(faceMn, Math.min(a, c));
                                faceMx = Math.max(faceMx, Math.max(a, c));
                                if (f > 0) {
                                    // cell i0 + f − 1, between the last face and this one
                                    float mn = Math.min(lastMn, faceMn);
                                    float mx = Math.max(lastMx, faceMx);
                                    float slack = mn == mx ? 0f : blockSlack;
                                    if (filter.mayShow(lowered(mn, slack), raised(mx, slack), b, p + f - 1)) {
                                        mask |= 1L << cellBit(i0 + f - 1, j, k);
                                    }
                                }
                                lastMn = faceMn;
                                lastMx = faceMx;
                            }
                        }
                    }
                    masks[b] = mask;
                }
            }
        });
        return masks;
    }

    /** What a block scan computes for block {@code b}, whose cells are i0..i1, j0..j1, k0..k1 (clamped to the grid's cells). */
    interface BlockVisitor {
        void block(float[] lo, float[] hi, int b, int i0, int i1, int j0, int j1, int k0, int k1);
    }

    /**
     * Bounds made by {@code visitor} for every block of a grid of nx ny nz voxels (the layout above), on all
     * cores: the one loop behind the trilinear bounds here and the tricubic ones of {@link TricubicVolume}.
     */
    static BlockBounds scan(int nx, int ny, int nz, BlockVisitor visitor) {
        // cells per axis: n − 1, but at least one so that a flat axis still has a block
        final int bx = blocks(nx);
        final int by = blocks(ny);
        final int bz = blocks(nz);
        final int cx = Math.max(0, nx - 2);
        final int cy = Math.max(0, ny - 2);
        final int cz = Math.max(0, nz - 2);
        final float[] lo = new float[bx * by * bz];
        final float[] hi = new float[bx * by * bz];
        IntStream.range(0, bz).parallel().forEach(kb -> {
            int k0 = kb << SHIFT;
            int k1 = Math.min(cz, k0 + SIZE - 1);
            for (int jb = 0; jb < by; jb++) {
                int j0 = jb << SHIFT;
                int j1 = Math.min(cy, j0 + SIZE - 1);
                for (int ib = 0; ib < bx; ib++) {
                    int i0 = ib << SHIFT;
                    visitor.block(lo, hi, ib + bx * (jb + by * kb), i0, Math.min(cx, i0 + SIZE - 1), j0, j1, k0, k1);
                }
            }
        });
        return new BlockBounds(bx, by, bz, lo, hi);
    }

    /** {min, max} of {@code values} over the box i0..i1, j0..j1, k0..k1 (inclusive) of an array with the given strides. */
    static float[] minMax(float[] values, int strideY, int strideZ, int i0, int i1, int j0, int j1, int k0, int k1) {
        float mn = Float.POSITIVE_INFINITY;
        float mx = Float.NEGATIVE_INFINITY;
        for (int k = k0; k <= k1; k++) {
            for (int j = j0; j <= j1; j++) {
                int p = strideY * j + strideZ * k;
                for (int i = i0; i <= i1; i++) {
                    float x = values[p + i];
                    mn = Math.min(mn, x);
                    mx = Math.max(mx, x);
                }
            }
        }
        return new float[] {mn, mx};
    }

    static int blocks(int n) {
        int cells = Math.max(1, n - 1);
        return (cells + SIZE - 1) >> SHIFT;
    }

    /** Blocks along x. */
    public int blocksX() {
        return bx;
    }

    public int blocksY() {
        return by;
    }

    public int blocksZ() {
        return bz;
    }

    public int blockCount() {
        return lo.length;
    }

    /** Lower bounds per block, x fastest. Shared, not copied: callers must not write to it. */
    public float[] lower() {
        return lo;
    }

    /** Upper bounds per block, x fastest. Shared, not copied: callers must not write to it. */
    public float[] upper() {
        return hi;
    }

    /**
     * Number of levels of {@link #upper(int)}: level l bounds aligned boxes of 2^l blocks per axis, and
     * the last level has a single box.
     */
    public int levels() {
        return upper.length;
    }

    /**
     * Upper bounds of level l, x fastest: entry (i, j, k) bounds blocks i·2^l .. (i + 1)·2^l − 1 and so
     * on. Level 0 is {@link #upper()}. Shared, not copied.
     */
    public float[] upper(int level) {
        return upper[level];
    }

    /**
     * The pyramid of upper bounds, {@code [l]} = {@link #upper(int) upper(l)}: for a running maximum, a
     * box whose entry does not exceed it holds no sample that could raise it. Shared, not copied.
     */
    public float[][] upperPyramid() {
        return upper;
    }

    /**
     * The pyramid of negated lower bounds, laid out as {@link #upperPyramid}: for a running minimum m, a
     * box whose entry does not exceed −m holds no sample below m (negation is exact in floats). Made on
     * first use and kept. Shared, not copied.
     */
    public float[][] negatedLowerPyramid() {
        float[][] p = negatedLower;
        if (p == null) {
            p = pyramidOf(b -> -lo[b]);
            negatedLower = p;
        }
        return p;
    }

    /**
     * The pyramid of max(|lower|, |upper|), laid out as {@link #upperPyramid}: a box whose entry is 0
     * holds only samples that are exactly 0 (a constant block's bounds are not widened), which add
     * nothing to a sum. Made on first use and kept. Shared, not copied.
     */
    public float[][] magnitudePyramid() {
        float[][] p = magnitude;
        if (p == null) {
            p = pyramidOf(b -> Math.max(Math.abs(lo[b]), Math.abs(hi[b])));
            magnitude = p;
        }
        return p;
    }

    /** The max-pyramid over {@code perBlock(b)} for every block b. */
    private float[][] pyramidOf(java.util.function.IntToDoubleFunction perBlock) {
        float[] base = new float[lo.length];
        for (int b = 0; b < base.length; b++) {
            base[b] = (float) perBlock.applyAsDouble(b);
        }
        return maxPyramid(base);
    }

    /** Boxes along x at level l. */
    public int levelBlocksX(int level) {
        return levelX[level];
    }

    /** Boxes along y at level l. */
    public int levelBlocksY(int level) {
        return levelY[level];
    }

    /** Bytes this structure holds. */
    public long bytes() {
        long n = 4L * lo.length;
        for (float[][] p : new float[][][] {upper, negatedLower, magnitude}) {
            for (int l = 0; p != null && l < p.length; l++) {
                n += 4L * p[l].length;
            }
        }
        return n;
    }
}
