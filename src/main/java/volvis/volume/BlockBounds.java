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
 * function change only re-derives which blocks are empty from these bounds. Memory: two floats per
 * block, 8 / 64 = 0.125 bytes per voxel.
 */
public final class BlockBounds {
    /** log2 of the block edge in cells. */
    public static final int SHIFT = 3;
    /** Block edge in cells. */
    public static final int SIZE = 1 << SHIFT;

    private final int bx;
    private final int by;
    private final int bz;
    private final float[] lo;
    private final float[] hi;

    private BlockBounds(int bx, int by, int bz, float[] lo, float[] hi) {
        this.bx = bx;
        this.by = by;
        this.bz = bz;
        this.lo = lo;
        this.hi = hi;
    }

    /** Computes the bounds of {@code v}, on all cores. */
    static BlockBounds of(Volume v) {
        final int nx = v.nx();
        final int ny = v.ny();
        final int nz = v.nz();
        // cells per axis: n − 1, but at least one so that a flat axis still has a block
        final int bx = blocks(nx);
        final int by = blocks(ny);
        final int bz = blocks(nz);
        final float[] lo = new float[bx * by * bz];
        final float[] hi = new float[bx * by * bz];
        final float[] values = v.values();
        IntStream.range(0, bz).parallel().forEach(kb -> {
            int k0 = kb << SHIFT;
            int k1 = Math.min(nz - 1, k0 + SIZE);
            for (int jb = 0; jb < by; jb++) {
                int j0 = jb << SHIFT;
                int j1 = Math.min(ny - 1, j0 + SIZE);
                for (int ib = 0; ib < bx; ib++) {
                    int i0 = ib << SHIFT;
                    int i1 = Math.min(nx - 1, i0 + SIZE);
                    float mn = Float.POSITIVE_INFINITY;
                    float mx = Float.NEGATIVE_INFINITY;
                    for (int k = k0; k <= k1; k++) {
                        for (int j = j0; j <= j1; j++) {
                            int p = nx * (j + ny * k);
                            for (int i = i0; i <= i1; i++) {
                                float x = values[p + i];
                                mn = Math.min(mn, x);
                                mx = Math.max(mx, x);
                            }
                        }
                    }
                    // the float interpolation's rounding error is a few ulps of the largest magnitude
                    // involved; a constant block interpolates exactly (a + f·0 = a), so it needs none,
                    // which lets MIP pass over a uniform background at the background's value
                    float slack = mn == mx ? 0f : 16 * Math.ulp(Math.max(Math.abs(mn), Math.abs(mx)));
                    int b = ib + bx * (jb + by * kb);
                    lo[b] = mn - slack;
                    hi[b] = mx + slack;
                }
            }
        });
        return new BlockBounds(bx, by, bz, lo, hi);
    }

    private static int blocks(int n) {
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

    /** Bytes this structure holds. */
    public long bytes() {
        return 8L * lo.length;
    }
}
