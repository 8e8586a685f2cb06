package volvis.render;

import volvis.volume.BlockBounds;
import volvis.volume.Volume;

/**
 * Cuts a ray's samples into runs, so that a ray function can pass over a whole run at once when it
 * cannot contribute. A run is [{@link #first}, {@link #last}] in sample indices. Without clearances a
 * run lies in one block of {@link BlockBounds}, {@link #block}. With clearances ({@link EmptyBlocks}),
 * a run that starts in an empty block b of clearance c extends through the cube of blocks within
 * Chebyshev distance c − 1 of b, all of them empty, and {@link #empty} says so; this is what lets a ray
 * cross a large empty region in one step. {@link #block} is −1 for a lone sample that rounding put
 * just outside the volume; the caller must sample it.
 *
 * <p>Exactness: runs hold the very positions the ray function samples, fl(x0 + fl(s·dx)) per axis,
 * because the walker computes them with the same float expression. That expression is monotone in s,
 * so if a run's first and last samples have their cells inside an axis-aligned box of blocks, every
 * sample between does too. The walker estimates the last sample from the box's exit plane, then checks
 * it and backs off if rounding put it outside the box. So an empty run holds only samples whose cells
 * lie in empty blocks, and the samples stay on the ray's regular grid.
 *
 * <p>Ray functions take their runs from one of two loops, so that each keeps only its per-sample body
 * (no call per sample): {@link #nextOccupied} for a transfer function's empty blocks, {@link #nextAbove}
 * for a running extreme against a pyramid of bounds. Without skipping, both hand out the whole ray as
 * one run. A ray function reads:
 * <pre>
 *   w.start(ray);
 *   for (int last; (last = w.nextOccupied()) &gt;= 0; ) {
 *       for (int s = w.first; s &lt;= last; s++) { ... the mode's sample ... }
 *   }
 * </pre>
 *
 * <p>One per thread and ray function; {@link #next} allocates nothing.
 */
final class BlockWalker {
    private static final int SHIFT = BlockBounds.SHIFT;
    /** The most blocks {@link #nextAbove} takes into one sampled run. */
    static final int CHAIN = 16;

    private final byte[] clearance;
    /** Bounds per box of each level ({@link BlockBounds#upperPyramid} and the like), or null. */
    private final float[][] pyramid;
    private final int levels;
    private final int[] levelX;
    private final int[] levelY;
    private final int blocksX;
    private final int blocksY;
    /** The last block coordinate on each axis (of the last cell, as {@link #blockOf} clamps it). */
    private final int lastBx;
    private final int lastBy;
    private final int lastBz;
    private final float xMax;
    private final float yMax;
    private final float zMax;
    private final int ixMax;
    private final int iyMax;
    private final int izMax;

    private float x0;
    private float y0;
    private float z0;
    private float dx;
    private float dy;
    private float dz;
    private float invDx;
    private float invDy;
    private float invDz;
    /** 1 where the ray moves towards +axis (sign bit clear), else 0: which side of a box it leaves by. */
    private int farX;
    private int farY;
    private int farZ;
    private int samples;
    private int nextSample;
    /** Block coordinates of the sample last located (or checked). */
    int bx;
    int by;
    int bz;

    /** The current run: samples first..last (inclusive). */
    int first;
    int last;
    /** The block of the run's first sample, or −1 (see the class comment). */
    int block;
    /** True if every sample of the run lies in a block the transfer function leaves transparent. */
    boolean empty;

    /** A walker over single blocks, for callers that judge each block themselves ({@link #locate} and the run methods). */
    BlockWalker(Volume v) {
        this(v, null, null, true);
    }

    /**
     * A walker whose {@link #nextOccupied} passes over the empty blocks of {@code clearance}; with null
     * (skipping off) it hands out each ray whole.
     */
    static BlockWalker overEmptyBlocks(Volume v, EmptyBlocks clearance) {
        return new BlockWalker(v, clearance != null ? clearance.clearance : null, null, clearance != null);
    }

    /**
     * A walker whose {@link #nextAbove} passes over boxes of {@code pyramid} (levels laid out as
     * {@link BlockBounds#upperPyramid}) whose bound does not exceed the running value; with null
     * (skipping off) it hands out each ray whole.
     */
    static BlockWalker overBounds(Volume v, float[][] pyramid) {
        return new BlockWalker(v, null, pyramid, pyramid != null);
    }

    private BlockWalker(Volume v, byte[] clearance, float[][] pyramid, boolean blocks) {
        // a walker that hands out whole rays needs no block structure: it is not built for it
        BlockBounds b = blocks ? v.blockBounds() : null;
        this.clearance = clearance;
        this.pyramid = pyramid;
        this.levels = pyramid != null ? pyramid.length : 0;
        this.levelX = new int[levels];
        this.levelY = new int[levels];
        for (int l = 0; l < levels; l++) {
            levelX[l] = b.levelBlocksX(l);
            levelY[l] = b.levelBlocksY(l);
        }
        this.blocksX = b != null ? b.blocksX() : 0;
        this.blocksY = b != null ? b.blocksY() : 0;
        this.lastBx = Math.max(0, v.nx() - 2) >> SHIFT;
        this.lastBy = Math.max(0, v.ny() - 2) >> SHIFT;
        this.lastBz = Math.max(0, v.nz() - 2) >> SHIFT;
        this.xMax = v.nx() - 1;
        this.yMax = v.ny() - 1;
        this.zMax = v.nz() - 1;
        this.ixMax = Math.max(0, v.nx() - 2);
        this.iyMax = Math.max(0, v.ny() - 2);
        this.izMax = Math.max(0, v.nz() - 2);
    }

    void start(Ray r) {
        x0 = r.x0;
        y0 = r.y0;
        z0 = r.z0;
        dx = r.dx;
        dy = r.dy;
        dz = r.dz;
        invDx = 1f / dx;
        invDy = 1f / dy;
        invDz = 1f / dz;
        farX = (Float.floatToRawIntBits(dx) >>> 31) ^ 1;
        farY = (Float.floatToRawIntBits(dy) >>> 31) ^ 1;
        farZ = (Float.floatToRawIntBits(dz) >>> 31) ^ 1;
        samples = r.samples;
        nextSample = r.firstSample;
    }

    /**
     * The next run that may hold a sample the transfer function does not leave transparent: passes
     * over the empty runs and returns the last sample of the run after them (its first is
     * {@link #first}), or −1 once the ray's samples are used up. Without clearances, the rest of the ray.
     */
    int nextOccupied() {
        while (nextSample < samples) {
            if (clearance == null) {
                return rest();
            }
            next();
            if (!empty) {
                return last;
            }
        }
        return -1;
    }

    /**
     * The next run that may hold a sample above {@code running}, for a ray function that keeps a
     * running maximum (of the values, or of their negation for a minimum): passes over the coarsest
     * boxes around each block whose pyramid bound does not exceed it, none of whose samples can change
     * the result, and returns the last sample of the run after them, the rest of the block (its first
     * is {@link #first}), or −1 once the ray's samples are used up. Without a pyramid, the rest of the ray.
     */
    int nextAbove(float running) {
        final float[][] p = pyramid;
        while (nextSample < samples) {
            if (p == null) {
                return rest();
            }
            int blk = locate();
            if (blk < 0) {
                single();
                return last;
            }
            if (p[0][blk] > running) {
                // sampled whole, with the blocks after it that are above the running value too
                chainAbove(p[0], running);
                return last;
            }
            // the coarsest box around the block that stays at or below the running value
            int l = 1;
            while (l < levels && p[l][(bx >> l) + levelX[l] * ((by >> l) + levelY[l] * (bz >> l))] <= running) {
                l++;
            }
            runInLevel(l - 1);
        }
        return -1;
    }

    /**
     * The next run, empty or not ({@link #empty} says which), for a ray function that must see the ends
     * of the empty runs too: returns its last sample (its first is {@link #first}), or −1 once the ray's
     * samples are used up. Without clearances, the rest of the ray, not empty.
     */
    int nextRun() {
        if (nextSample >= samples) {
            return -1;
        }
        if (clearance == null) {
            empty = false;
            return rest();
        }
        next();
        return last;
    }

    /** A run from the first sample not yet covered to the ray's last; returns that last. */
    private int rest() {
        first = nextSample;
        end(samples - 1);
        return last;
    }

    /** True while samples remain. */
    boolean hasNext() {
        return nextSample < samples;
    }

    /**
     * Starts the next run at the first sample not yet covered and returns that sample's block (also
     * in {@link #block}), or −1 if rounding put it outside the volume; then call one of the run methods.
     */
    int locate() {
        first = nextSample;
        block = blockOf(first);
        return block;
    }

    /** Ends the run at its first sample. */
    void single() {
        end(first);
    }

    /**
     * Ends the run before it leaves the cube of blocks within Chebyshev distance r of the located block:
     * checked exactly if {@code exact}, otherwise the estimate (see {@link #runInBox(int, int, int, int, int, int, boolean)}).
     */
    void runInCube(int r, boolean exact) {
        runInBox(bx - r, bx + r, by - r, by + r, bz - r, bz + r, exact);
    }

    /** Ends the run before it leaves the aligned box of 2^level blocks per axis around the located block. */
    void runInLevel(int level) {
        int x = (bx >> level) << level;
        int y = (by >> level) << level;
        int z = (bz >> level) << level;
        int e = (1 << level) - 1;
        runInBox(x, x + e, y, y + e, z, z + e);
    }

    /**
     * Moves to the next run of a walker with clearances: a lone sample outside the volume, or the run
     * through the located block (or, for an empty block, its cube of empty blocks). False once the ray's
     * samples are used up.
     */
    boolean next() {
        if (nextSample >= samples) {
            return false;
        }
        int b = locate();
        if (b < 0) {
            empty = false;
            single();
            return true;
        }
        // a block of clearance ±c heads a cube of radius c − 1 of blocks that are all empty (+) or all
        // not empty (−)
        int c = clearance != null ? clearance[b] : 0;
        empty = c > 0;
        // only a run passed over must end exactly in its cube; a sampled one may run a sample into the next
        runInCube(Math.max(0, Math.abs(c) - 1), empty);
        return true;
    }

    /** Ends the run started at {@link #first} before it leaves blocks [lx, hx] x [ly, hy] x [lz, hz]. */
    private void runInBox(int lx, int hx, int ly, int hy, int lz, int hz) {
        runInBox(lx, hx, ly, hy, lz, hz, true);
    }

    /**
     * As {@link #runInBox(int, int, int, int, int, int)}; with {@code exact} false, for a run the caller
     * samples whole, the end is the estimate unchecked: it may be a sample short of the box's exit (the
     * next run starts in the box again) or a sample past it (one sample of the next box is taken here,
     * which sampling it anyway makes harmless). Either way each sample is in exactly one run, and every
     * run passed over is checked, so the skipping stays exact. This spares the check's block look-up on
     * the runs that are sampled, which on a brain outnumber the skipped ones.
     */
    private void runInBox(int lx, int hx, int ly, int hy, int lz, int hz, boolean exact) {
        int s = first;
        // the box's exit plane on each axis in sample units: its far side along the ray; a run ends
        // before the first sample past it. The side comes from the sign bit, not a branch, so that the
        // compiled loop does not deoptimise when a new view turns a sign. On an axis the ray does not
        // move along, the plane is ∞ away (1/0 = ∞); only a start exactly on the plane gives
        // 0·∞ = NaN, which makes the estimate fail and the run a single sample.
        float ex = (((lx + farX * (hx + 1 - lx)) << SHIFT) - x0) * invDx;
        float ey = (((ly + farY * (hy + 1 - ly)) << SHIFT) - y0) * invDy;
        float ez = (((lz + farZ * (hz + 1 - lz)) << SHIFT) - z0) * invDz;
        float exit = ex < ey ? ex : ey;
        exit = exit < ez ? exit : ez;
        int end = endBefore(exit, exact);
        if (!exact) {
            end(end);
            return;
        }
        // the estimate may be off by one either way through rounding; check the run's last sample
        if (end > s && !inBox(end, lx, hx, ly, hy, lz, hz)) {
            end--;
            if (end > s && !inBox(end, lx, hx, ly, hy, lz, hz)) {
                end = s;
            }
        }
        end(end);
    }

    /**
     * The last sample before exit plane {@code exit} (in sample units): ⌈exit⌉ − 1, at least the run's first
     * and at most the ray's last. A NaN exit (see {@link #runInBox(int, int, int, int, int, int, boolean)}) gives
     * the ray's last sample if {@code exact} (the check then makes the run a single sample), else the first.
     */
    private int endBefore(float exit, boolean exact) {
        int end = samples - 1;
        if (exit <= end) {
            int e = (int) exit;
            end = Math.max(first, e == exit ? e - 1 : e);
        } else if (Float.isNaN(exit) && !exact) {
            end = first;
        }
        return end;
    }

    /**
     * Ends a sampled run that starts in the located block, whose bound is above {@code running}: through
     * that block and on through the blocks the ray enters next, while theirs are above it too, up to
     * {@link #CHAIN} blocks. A ray through bright matter crosses many such blocks in a row (on the stent's MIP
     * three of four sampled blocks follow another); one run for them spares a block's location and a return
     * to the ray function each. The next block is the neighbour across the face by which the exit planes say
     * the ray leaves, and the end is their estimate, unchecked: rounding may make either differ from the
     * samples' own blocks, which only means that a few more samples are taken than the bounds require. A run
     * passed over is never formed here, so the skipping stays exact, and the pixels are those of one run per
     * block. The running value is the one when the run starts: later blocks are not judged against the
     * maximum the run itself raises.
     */
    private void chainAbove(float[] p0, float running) {
        int x = bx;
        int y = by;
        int z = bz;
        // each axis's exit plane from the current block in sample units, as runInBox finds it for one block
        float ex = (((x + farX) << SHIFT) - x0) * invDx;
        float ey = (((y + farY) << SHIFT) - y0) * invDy;
        float ez = (((z + farZ) << SHIFT) - z0) * invDz;
        int sx = 2 * farX - 1;
        int sy = 2 * farY - 1;
        int sz = 2 * farZ - 1;
        int lastSample = samples - 1;
        float exit = Math.min(ex, Math.min(ey, ez));
        // a NaN or an exit past the ray's last sample ends the chain
        for (int n = 1; n < CHAIN && exit < lastSample; n++) {
            if (ex == exit) {
                x += sx;
                if (x < 0 || x > lastBx || p0[x + blocksX * (y + blocksY * z)] <= running) {
                    break;
                }
                ex = (((x + farX) << SHIFT) - x0) * invDx;
            } else if (ey == exit) {
                y += sy;
                if (y < 0 || y > lastBy || p0[x + blocksX * (y + blocksY * z)] <= running) {
                    break;
                }
                ey = (((y + farY) << SHIFT) - y0) * invDy;
            } else {
                z += sz;
                if (z < 0 || z > lastBz || p0[x + blocksX * (y + blocksY * z)] <= running) {
                    break;
                }
                ez = (((z + farZ) << SHIFT) - z0) * invDz;
            }
            exit = Math.min(ex, Math.min(ey, ez));
        }
        end(endBefore(exit, false));
    }

    private void end(int end) {
        last = end;
        nextSample = end + 1;
    }

    private boolean inBox(int s, int lx, int hx, int ly, int hy, int lz, int hz) {
        // blockOf overwrites the located block's coordinates; the run needs them no more
        // all six differences non-negative, tested at once through their sign bits
        return (blockOf(s) | (bx - lx) | (hx - bx) | (by - ly) | (hy - by) | (bz - lz) | (hz - bz)) >= 0;
    }

    /** The block of sample s's cell, as the samplers choose the cell; −1 outside the volume. */
    private int blockOf(int s) {
        float x = x0 + s * dx;
        float y = y0 + s * dy;
        float z = z0 + s * dz;
        if (!(x >= 0 && y >= 0 && z >= 0 && x <= xMax && y <= yMax && z <= zMax)) {
            return -1;
        }
        int i = Math.min((int) x, ixMax);
        int j = Math.min((int) y, iyMax);
        int k = Math.min((int) z, izMax);
        bx = i >> SHIFT;
        by = j >> SHIFT;
        bz = k >> SHIFT;
        return bx + blocksX * (by + blocksY * bz);
    }
}
