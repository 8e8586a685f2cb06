package volvis.render;

import java.util.Arrays;
import java.util.function.BooleanSupplier;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.BlockBounds;

/**
 * Which blocks of a volume the transfer function (1D, or Levoy's 2D widgets) leaves fully transparent, and how far each empty
 * block is from the nearest one that is not. Block b is empty when the step-corrected opacity is 0 at
 * every table entry from index(lo[b]) to index(hi[b]): the table index is monotone in the value, so
 * every sample of the block maps into that range, and skipping the block's samples leaves the image
 * unchanged.
 *
 * <p>{@link #clearance}[b] is, for an empty block, the Chebyshev distance c > 0 in blocks to the nearest
 * non-empty block, capped at {@link #MAX_CLEARANCE}: every block within distance c − 1 of b is empty, so
 * a ray may pass over that whole cube of blocks at once ({@link BlockWalker}). For a non-empty block it
 * is −c, c the distance to the nearest empty block: the ray samples the whole cube of radius c − 1 in
 * one run, with no block look-ups on the way. Blocks beyond the grid count as neither: no sample lies
 * there.
 *
 * <p>For the 2D transfer function and trilinear samples it may also hold, per block, which of its cells a widget
 * may show ({@link #cells}), judged from each cell's own value bounds and gradient bound: a finer test a ray
 * function makes per sample before interpolating. A block none of whose cells shows is empty.
 *
 * <p>Derived from the volume's {@link BlockBounds} (kept with the volume) and the transfer function's
 * table; the renderer keeps the last one and re-derives it only when the volume, the table or the step
 * change: O(1) per block for the flags, by a prefix count over the table, and O(cap) per block for the
 * distances, by the separable form of the L∞ distance transform,
 * d(p) = min_qz max(|pz − qz|, min_qy max(|py − qy|, min_qx max(|px − qx|, [q not empty] ? 0 : ∞))).
 * The 2D function's cell masks add a pass over the cells of the blocks not empty by their bounds (64 a block).
 */
final class EmptyBlocks {
    /** The largest clearance stored: bigger cubes pay little more, and the cap bounds the transform's cost. */
    static final int MAX_CLEARANCE = 12;

    private final BlockBounds bounds;
    /** The gradient bounds the flags used (2D transfer function), or null (1D). */
    private final float[] gradientBounds;
    /** What the flags were derived from, compared by content: the step-corrected opacities (1D) or the widgets (2D). */
    private final float[] key;
    final byte[] clearance;
    /**
     * Per block, the mask of its cells that may show ({@link BlockBounds#cellMasks}, bit {@link BlockBounds#cellBit}),
     * for trilinear samples; null where not built. A ray function may pass over a sample whose cell's bit is 0.
     */
    final long[] cells;
    /** The marker in {@link #gradientBounds} of clearances derived from isovalues, so that no other key matches them. */
    private static final float[] ISOVALUES = new float[0];

    private EmptyBlocks(BlockBounds bounds, float[] gradientBounds, float[] key, byte[] clearance, long[] cells) {
        this.bounds = bounds;
        this.gradientBounds = gradientBounds;
        this.key = key;
        this.clearance = clearance;
        this.cells = cells;
    }

    /** The clearances for {@code bounds} under {@code table}, whose step-corrected opacities are {@code alpha}. */
    static EmptyBlocks of(BlockBounds bounds, TransferFunction.Table table, float[] alpha) {
        // opaque[i] = number of entries below i with non-zero opacity
        int[] opaque = new int[alpha.length + 1];
        for (int i = 0; i < alpha.length; i++) {
            opaque[i + 1] = opaque[i] + (alpha[i] > 0f ? 1 : 0);
        }
        float[] lo = bounds.lower();
        float[] hi = bounds.upper();
        boolean[] empty = new boolean[lo.length];
        java.util.stream.IntStream.range(0, bounds.blocksZ()).parallel().forEach(k -> {
            for (int b = k * bounds.blocksX() * bounds.blocksY(), end = b + bounds.blocksX() * bounds.blocksY(); b < end; b++) {
                empty[b] = opaque[table.index(hi[b]) + 1] == opaque[table.index(lo[b])];
            }
        });
        return new EmptyBlocks(bounds, null, key1D(table, alpha), clearances(bounds, empty), null);
    }

    /**
     * What makes a 1D function's blocks empty: its step-corrected opacities and where the table puts values among them
     * (its start and scale). Two functions of the same shape over other value ranges have the same opacities.
     */
    private static float[] key1D(TransferFunction.Table table, float[] alpha) {
        float[] key = Arrays.copyOf(alpha, alpha.length + 2);
        key[alpha.length] = table.lo;
        key[alpha.length + 1] = table.scale;
        return key;
    }

    /**
     * The masks of the cells {@code filter} lets show in the blocks not {@code empty}; a block where none
     * does is made empty.
     */
    private static long[] cellMasks(volvis.volume.Volume v, boolean[] empty, BlockBounds.CellFilter filter, BooleanSupplier stop) {
        boolean[] scan = new boolean[empty.length];
        for (int b = 0; b < empty.length; b++) {
            scan[b] = !empty[b];
        }
        long[] cells = BlockBounds.cellMasks(v, scan, filter, stop);
        for (int b = 0; b < empty.length; b++) {
            empty[b] = cells[b] == 0;
        }
        return cells;
    }

    /**
     * The clearances for {@code bounds} under Levoy's widgets, with {@code gradientBounds} the largest
     * gradient magnitude per block ({@link volvis.volume.GradientVolume#blockMaxMagnitude}). A widget is
     * non-zero only where |f − f_v| ≤ r |∇f| (eq. 3), so it cannot touch a block whose value range
     * [lo, hi] misses [f_v − r g, f_v + r g], g the block's largest magnitude; a block no widget can
     * touch is empty.
     */
    static EmptyBlocks of2D(BlockBounds bounds, float[] gradientBounds, TransferFunction2D.Packed widgets) {
        return of2D(bounds, gradientBounds, widgets, null, null, () -> false);
    }

    /**
     * {@link #of2D(BlockBounds, float[], TransferFunction2D.Packed)} with the {@link #cells} of {@code cellsOf},
     * the volume whose trilinear bounds {@code bounds} are, and {@code levels} its gradient's cell levels
     * ({@link volvis.volume.GradientVolume#cellLevels}) under {@code gradientBounds} (either null: none): a cell
     * shows if some widget reaches its bounds at its level's gradient bound. A block none of whose cells shows is empty.
     * Building the masks throws {@link java.util.concurrent.CancellationException} once {@code stop} says so.
     */
    static EmptyBlocks of2D(BlockBounds bounds, float[] gradientBounds, TransferFunction2D.Packed widgets,
            volvis.volume.Volume cellsOf, byte[] levels, BooleanSupplier stop) {
        float[] lo = bounds.lower();
        float[] hi = bounds.upper();
        boolean[] empty = new boolean[lo.length];
        java.util.stream.IntStream.range(0, bounds.blocksZ()).parallel().forEach(k -> {
            for (int b = k * bounds.blocksX() * bounds.blocksY(), end = b + bounds.blocksX() * bounds.blocksY(); b < end; b++) {
                empty[b] = !touches(widgets, lo[b], hi[b], gradientBounds[b]);
            }
        });
        long[] cells = cellsOf == null || levels == null ? null : cellMasks(cellsOf, empty, (l, h, b, c) ->
                touches(widgets, l, h, volvis.volume.GradientVolume.cellBound(gradientBounds[b], levels[c])), stop);
        return new EmptyBlocks(bounds, gradientBounds, key2D(widgets), clearances(bounds, empty), cells);
    }

    /**
     * True if some widget may be non-zero at a value in [lo, hi] with a gradient magnitude up to {@code gradBound}:
     * a widget is non-zero only where |f − f_v| ≤ r |∇f| (eq. 3), so it cannot touch values outside
     * [f_v − r g, f_v + r g].
     */
    private static boolean touches(TransferFunction2D.Packed widgets, float lo, float hi, float gradBound) {
        for (int w = 0; w < widgets.size(); w++) {
            float reach = widgets.radius[w] * gradBound;
            if (widgets.alpha[w] > 0f && widgets.base[w] + reach >= lo && widgets.base[w] - reach <= hi) {
                return true;
            }
        }
        return false;
    }

    /**
     * The clearances for {@code bounds} and the isovalues {@code iso}: a block is empty when every isovalue
     * lies strictly below its lower bound or above its upper one, so that every sample whose cell lies in
     * it is on one side of each. The bounds cover the trilinear footprint (one voxel past the block on
     * the far side), so blocks that touch share voxels: along a chain of empty blocks the field stays on
     * one side of each isovalue, and a ray that crosses none between its samples crosses none between
     * them either. A block with NaN bounds is not empty.
     */
    static EmptyBlocks ofIsovalues(BlockBounds bounds, float[] iso) {
        float[] lo = bounds.lower();
        float[] hi = bounds.upper();
        boolean[] empty = new boolean[lo.length];
        for (int b = 0; b < lo.length; b++) {
            boolean free = lo[b] <= hi[b];
            for (int j = 0; j < iso.length && free; j++) {
                free = iso[j] < lo[b] || iso[j] > hi[b];
            }
            empty[b] = free;
        }
        return new EmptyBlocks(bounds, ISOVALUES, iso.clone(), clearances(bounds, empty), null);
    }

    /** {@link #boundaryBlocks}, made on first use. */
    private int[] boundary;

    /**
     * The blocks that are not empty and have a face neighbour that is empty or beyond the grid, in index
     * order: where a ray can first meet a block that is not empty ({@link FirstHits}). Made once, on first use.
     */
    synchronized int[] boundaryBlocks() {
        if (boundary == null) {
            boundary = boundaryOf(clearance, bounds);
        }
        return boundary;
    }

    /**
     * The blocks of {@code bounds}'s grid that {@code c} marks as not empty (negative, as {@link #clearance}; −1 where an
     * empty block is within one) with a face neighbour that it marks empty (positive) or beyond the grid, in index order.
     */
    static int[] boundaryOf(byte[] c, BlockBounds bounds) {
        int nx = bounds.blocksX();
        int ny = bounds.blocksY();
        int nz = bounds.blocksZ();
        // counted first, so that the list is allocated at its size (a 512³ volume has 2.1 M blocks, a few % of them boundary)
        int[] list = null;
        for (int pass = 0, n = 0; pass < 2; pass++, n = 0) {
            for (int k = 0, b = 0; k < nz; k++) {
                for (int j = 0; j < ny; j++) {
                    for (int i = 0; i < nx; i++, b++) {
                        // a block that is not empty with an empty block within one has clearance −1
                        if (c[b] == -1 ? i == 0 || i == nx - 1 || j == 0 || j == ny - 1 || k == 0 || k == nz - 1
                                || c[b - 1] > 0 || c[b + 1] > 0 || c[b - nx] > 0 || c[b + nx] > 0
                                || c[b - nx * ny] > 0 || c[b + nx * ny] > 0
                                : c[b] < 0 && (i == 0 || i == nx - 1 || j == 0 || j == ny - 1 || k == 0 || k == nz - 1)) {
                            if (list != null) {
                                list[n] = b;
                            }
                            n++;
                        }
                    }
                }
            }
            if (list == null) {
                list = new int[n];
            }
        }
        return list;
    }

    /** True if these clearances were derived from the same bounds and isovalues. */
    boolean isForIsovalues(BlockBounds b, float[] iso) {
        return bounds == b && gradientBounds == ISOVALUES && Arrays.equals(key, iso);
    }

    /** True if these clearances were derived from the same bounds, opacities and table range. */
    boolean isFor(BlockBounds b, TransferFunction.Table table, float[] alpha) {
        return bounds == b && gradientBounds == null && Arrays.equals(key, key1D(table, alpha));
    }

    /** True if these clearances were derived from the same bounds, gradient bounds and widgets. */
    boolean isFor2D(BlockBounds b, float[] g, TransferFunction2D.Packed widgets) {
        return bounds == b && gradientBounds == g && Arrays.equals(key, key2D(widgets));
    }

    private static float[] key2D(TransferFunction2D.Packed widgets) {
        int n = widgets.size();
        float[] k = new float[3 * n];
        for (int w = 0; w < n; w++) {
            k[3 * w] = widgets.base[w];
            k[3 * w + 1] = widgets.radius[w];
            k[3 * w + 2] = widgets.alpha[w];
        }
        return k;
    }

    private static byte[] clearances(BlockBounds bounds, boolean[] empty) {
        int nx = bounds.blocksX();
        int ny = bounds.blocksY();
        int nz = bounds.blocksZ();
        int words = (nx + 63) >>> 6;
        // one bit a block, a row of blocks in whole words; a row's last word keeps the bits past the grid clear
        long lastWord = (nx & 63) == 0 ? -1L : (1L << nx) - 1;
        long[] emptyBits = new long[ny * nz * words];
        long[] fullBits = new long[emptyBits.length];
        byte[] clearance = new byte[empty.length];
        for (int row = 0, b = 0; row < ny * nz; row++) {
            for (int w = 0; w < words; w++) {
                long bits = 0;
                for (int i = w << 6; i < Math.min(nx, (w + 1) << 6); i++, b++) {
                    bits |= (empty[b] ? 1L : 0L) << i;
                    clearance[b] = (byte) (empty[b] ? MAX_CLEARANCE : -MAX_CLEARANCE);
                }
                emptyBits[row * words + w] = bits;
                fullBits[row * words + w] = ~bits & (w == words - 1 ? lastWord : -1L);
            }
        }
        // the empty blocks' distances to the nearest full one and the full blocks' to the nearest empty one, on two
        // cores when there are: each map writes only its own blocks (a dilation of the full blocks reaches empty ones
        // only), so they share the array without a race (a byte array's elements are written singly)
        java.util.concurrent.CompletableFuture<Void> toFull = java.util.concurrent.CompletableFuture.runAsync(
                () -> distances(fullBits, clearance, 1, nx, ny, nz));
        distances(emptyBits, clearance, -1, nx, ny, nz);
        toFull.join();
        return clearance;
    }

    /**
     * Writes {@code sign} · the L∞ distance in blocks to the nearest {@code features} block (bits as
     * {@link #clearances} lays them out) for the blocks within {@link #MAX_CLEARANCE} − 1 of one but not features
     * themselves, into {@code out}; the others keep what they hold. The blocks within distance t of a feature are the
     * features dilated t times by the 3 x 3 x 3 cube, and a dilation is an OR of shifted bit sets: each block's
     * distance is the first t whose dilation holds it. The dilations are separable (x, then y, then z), and their
     * partial results stay on the grid's rows and slices, so no block outside it is needed (a row's bits past its
     * last block join in the x shifts only, as points of no feature). O(cap) word operations per 64 blocks and one
     * write per block: a few milliseconds for the 2.1 M blocks of a 512³ volume, which each step of a transfer
     * function's drag pays before its frame.
     */
    private static void distances(long[] features, byte[] out, int sign, int nx, int ny, int nz) {
        int words = (nx + 63) >>> 6;
        int rows = ny * nz;
        long[] covered = features.clone();
        long[] alongX = new long[covered.length];
        long[] alongY = new long[covered.length];
        long[] next = new long[covered.length];
        for (int t = 1; t < MAX_CLEARANCE; t++) {
            for (int row = 0; row < rows; row++) {
                int w0 = row * words;
                for (int w = 0; w < words; w++) {
                    long c = covered[w0 + w];
                    long below = w > 0 ? covered[w0 + w - 1] >>> 63 : 0L;
                    long above = w + 1 < words ? covered[w0 + w + 1] << 63 : 0L;
                    alongX[w0 + w] = c | c << 1 | below | c >>> 1 | above;
                }
            }
            for (int k = 0; k < nz; k++) {
                for (int j = 0; j < ny; j++) {
                    int w0 = (k * ny + j) * words;
                    for (int w = 0; w < words; w++) {
                        long c = alongX[w0 + w];
                        if (j > 0) {
                            c |= alongX[w0 - words + w];
                        }
                        if (j + 1 < ny) {
                            c |= alongX[w0 + words + w];
                        }
                        alongY[w0 + w] = c;
                    }
                }
            }
            int slice = ny * words;
            for (int k = 0; k < nz; k++) {
                for (int w = k * slice; w < (k + 1) * slice; w++) {
                    long c = alongY[w];
                    if (k > 0) {
                        c |= alongY[w - slice];
                    }
                    if (k + 1 < nz) {
                        c |= alongY[w + slice];
                    }
                    next[w] = c;
                }
            }
            // the blocks this dilation reached first (none of them a feature: those were covered at t = 0)
            byte d = (byte) (sign * t);
            for (int w = 0; w < next.length; w++) {
                long fresh = next[w] & ~covered[w];
                if (fresh != 0) {
                    int row = w / words;
                    int b0 = row * nx + ((w - row * words) << 6);
                    int end = (row + 1) * nx;
                    do {
                        int b = b0 + Long.numberOfTrailingZeros(fresh);
                        if (b < end) {
                            out[b] = d;
                        }
                        fresh &= fresh - 1;
                    } while (fresh != 0);
                }
            }
            long[] swap = covered;
            covered = next;
            next = swap;
        }
    }
}
