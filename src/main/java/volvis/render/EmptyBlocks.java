package volvis.render;

import volvis.tf.TransferFunction;
import volvis.volume.BlockBounds;

/**
 * Which blocks of a volume the 1D transfer function leaves fully transparent, and how far each empty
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
 * <p>Derived from the volume's {@link BlockBounds} (kept with the volume) and the transfer function's
 * table; the renderer keeps the last one and re-derives it only when the volume, the table or the step
 * change: O(1) per block for the flags, by a prefix count over the table, and O(cap) per block for the
 * distances, by the separable form of the L∞ distance transform,
 * d(p) = min_qz max(|pz − qz|, min_qy max(|py − qy|, min_qx max(|px − qx|, [q not empty] ? 0 : ∞))).
 */
final class EmptyBlocks {
    /** The largest clearance stored: bigger cubes pay little more, and the cap bounds the transform's cost. */
    static final int MAX_CLEARANCE = 12;

    private final BlockBounds bounds;
    private final TransferFunction.Table table;
    private final double step;
    final byte[] clearance;

    private EmptyBlocks(BlockBounds bounds, TransferFunction.Table table, double step, byte[] clearance) {
        this.bounds = bounds;
        this.table = table;
        this.step = step;
        this.clearance = clearance;
    }

    /** The clearances for {@code bounds} under {@code table}, whose step-corrected opacities are {@code alpha}. */
    static EmptyBlocks of(BlockBounds bounds, TransferFunction.Table table, double step, float[] alpha) {
        // opaque[i] = number of entries below i with non-zero opacity
        int[] opaque = new int[alpha.length + 1];
        for (int i = 0; i < alpha.length; i++) {
            opaque[i + 1] = opaque[i] + (alpha[i] > 0f ? 1 : 0);
        }
        float[] lo = bounds.lower();
        float[] hi = bounds.upper();
        int nx = bounds.blocksX();
        int ny = bounds.blocksY();
        int nz = bounds.blocksZ();
        boolean[] empty = new boolean[lo.length];
        boolean[] full = new boolean[lo.length];
        for (int b = 0; b < lo.length; b++) {
            empty[b] = opaque[table.index(hi[b]) + 1] == opaque[table.index(lo[b])];
            full[b] = !empty[b];
        }
        byte[] toFull = distances(full, nx, ny, nz);
        byte[] toEmpty = distances(empty, nx, ny, nz);
        byte[] clearance = new byte[lo.length];
        for (int b = 0; b < lo.length; b++) {
            clearance[b] = empty[b] ? toFull[b] : (byte) -toEmpty[b];
        }
        return new EmptyBlocks(bounds, table, step, clearance);
    }

    /** The L∞ distance in blocks from each block to the nearest {@code feature} block, capped. */
    private static byte[] distances(boolean[] feature, int nx, int ny, int nz) {
        byte[] d = new byte[feature.length];
        // along x: the distance to the nearest feature in the row, by a sweep each way
        for (int row = 0; row < ny * nz; row++) {
            int p0 = row * nx;
            int run = MAX_CLEARANCE;
            for (int i = 0; i < nx; i++) {
                run = feature[p0 + i] ? 0 : Math.min(MAX_CLEARANCE, run + 1);
                d[p0 + i] = (byte) run;
            }
            run = MAX_CLEARANCE;
            for (int i = nx - 1; i >= 0; i--) {
                run = feature[p0 + i] ? 0 : Math.min(MAX_CLEARANCE, run + 1);
                d[p0 + i] = (byte) Math.min(d[p0 + i], run);
            }
        }
        d = minMaxPass(d, nx, ny, nz, nx, ny);
        return minMaxPass(d, nx, ny, nz, nx * ny, nz);
    }

    /** out(p) = min over |δ| < cap of max(|δ|, in(p + δ·stride)), along an axis of {@code n} blocks. */
    private static byte[] minMaxPass(byte[] in, int nx, int ny, int nz, int stride, int n) {
        byte[] out = new byte[in.length];
        for (int p = 0; p < in.length; p++) {
            int c = (p / stride) % n;
            int best = in[p];
            for (int delta = 1; delta < best; delta++) {
                if (c - delta >= 0) {
                    best = Math.min(best, Math.max(delta, in[p - delta * stride]));
                }
                if (c + delta < n) {
                    best = Math.min(best, Math.max(delta, in[p + delta * stride]));
                }
            }
            out[p] = (byte) best;
        }
        return out;
    }

    boolean isFor(BlockBounds b, TransferFunction.Table t, double s) {
        return bounds == b && table == t && step == s;
    }
}
