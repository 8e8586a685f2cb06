package volvis.render;

import volvis.tf.TransferFunction2D;
import volvis.volume.BlockBounds;
import volvis.volume.Cell;
import volvis.volume.GradientVolume;
import volvis.volume.TricubicVolume;
import volvis.volume.Volume;

/**
 * Compositing through Levoy's gradient-based 2D transfer function (Levoy 1988, eq. 3): each sample's
 * opacity comes from its value and its gradient magnitude, corrected for the step; otherwise as
 * {@link CompositeFunction}. With skipping on, runs of samples in blocks that no widget can reach
 * ({@link EmptyBlocks#of2D}) are passed over: their opacities are all 0, so the sums are unchanged.
 * With trilinear sampling, a sample in a cell that no widget reaches over the cell's value bounds at its
 * gradient bound ({@link EmptyBlocks#cells}, in full-quality frames) is passed over before it is interpolated, and a
 * sample whose value no widget reaches at its cell's bound of the gradient magnitude
 * ({@link GradientVolume#cellLevels}, {@link TransferFunction2D.Packed#mayReach}) before its gradient is: their
 * opacities are 0 as well.
 */
final class TransferFunction2DFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("tf2d", "2D transfer function",
            ModeDefinition.Colouring.TRANSFER_FUNCTION_2D, ModeDefinition.Lighting.OPTIONAL, ModeDefinition.Skipping.TRANSPARENT_BLOCKS,
            ModeDefinition.Samples.ALONG_THE_RAY, TransferFunction2DFunction::new);

    private static final int BS = BlockBounds.SHIFT;

    private final Frame f;
    private final Volume volume;
    private final GradientVolume gradient;
    private final TransferFunction2D.Packed widgets;
    private final float[] cubicWork = new float[TricubicVolume.WORK_LENGTH];
    /** Hands out the runs outside transparent blocks (the whole ray when the frame does not skip). */
    private final BlockWalker walker;

    /** Per block, the largest gradient magnitude of its cells ({@link GradientVolume#blockMaxMagnitude}), for the trilinear path. */
    private final float[] reach;
    /** Per cell, its level under its block's bound ({@link GradientVolume#cellLevels}), for the trilinear path; null without room. */
    private final byte[] cellLevels;
    /** Per block, its cells that may show ({@link EmptyBlocks#cells}), for the trilinear path; null when the frame has none. */
    private final long[] cells;
    private final int blocksX;
    private final int blocksY;
    private final int ixMax;
    private final int iyMax;
    private final int izMax;

    TransferFunction2DFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.gradient = f.gradient;
        this.widgets = f.widgets;
        this.walker = BlockWalker.overEmptyBlocks(f.volume, f.emptyBlocks);
        this.reach = f.trilinear ? f.gradient.blockMaxMagnitude() : null;
        this.cellLevels = f.trilinear ? f.gradient.cellLevels() : null;
        this.cells = f.trilinear && f.emptyBlocks != null ? f.emptyBlocks.cells : null;
        BlockBounds bb = f.volume.blockBounds();
        this.blocksX = bb.blocksX();
        this.blocksY = bb.blocksY();
        this.ixMax = Math.max(0, f.volume.nx() - 2);
        this.iyMax = Math.max(0, f.volume.ny() - 2);
        this.izMax = Math.max(0, f.volume.nz() - 2);
    }

    /**
     * |g|, as a float: the sum of the float squares, unless it nears a float's limits (a gradient below about 1e-15
     * or above 1e15 per unit, whatever the data's units: densities of 1e-24, 1e20), where the squares would underflow
     * or overflow; those are summed with the components scaled by a power of two near their largest, which rounds as
     * the plain sum does at ordinary magnitudes, and the root scaled back.
     */
    static float magnitude(float[] g) {
        float s = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        if (s >= 0x1p-100f && s <= 0x1p100f) {
            return (float) Math.sqrt(s);
        }
        float m = Math.max(Math.abs(g[0]), Math.max(Math.abs(g[1]), Math.abs(g[2])));
        if (!(m > 0) || m == Float.POSITIVE_INFINITY) {
            // zero, NaN or infinite: as the plain sum gives it
            return (float) Math.sqrt(s);
        }
        int e = Math.getExponent(m);
        float x = Math.scalb(g[0], -e);
        float y = Math.scalb(g[1], -e);
        float z = Math.scalb(g[2], -e);
        return Math.scalb((float) Math.sqrt(x * x + y * y + z * z), e);
    }

    @Override
    public int trace(Ray ray) {
        final Frame fr = f;
        final Volume vol = volume;
        final boolean trilinear = fr.trilinear;
        final TricubicVolume cubic = fr.cubic;
        final boolean shading = fr.shading;
        final float stop = fr.earlyTermination;
        final float dirX = (float) ray.dirX;
        final float dirY = (float) ray.dirY;
        final float dirZ = (float) ray.dirZ;
        final BlockWalker w = walker;
        // scratch as locals, not fields: escape analysis keeps them in registers, where fields would be
        // stored to memory at every sample
        final Cell c = new Cell();
        final float[] grad = new float[3];
        final float[] light = new float[2];
        final float[] rgba = new float[4];
        final byte[] levels = cellLevels;
        final long[] shows = cells;
        float r = 0;
        float g = 0;
        float b = 0;
        float a = 0;
        w.start(ray);
        int end;
        march:
        while ((end = w.nextOccupied()) >= 0) {
            for (int s = w.first; s <= end; s++) {
                float x = ray.x0 + s * ray.dx;
                float y = ray.y0 + s * ray.dy;
                float z = ray.z0 + s * ray.dz;
                float v;
                if (trilinear) {
                    // the cell is found once, for the value and the gradient
                    if (vol.contains(x, y, z)) {
                        int ci = Math.min((int) x, ixMax);
                        int cj = Math.min((int) y, iyMax);
                        int ck = Math.min((int) z, izMax);
                        int blk = (ci >> BS) + blocksX * ((cj >> BS) + blocksY * (ck >> BS));
                        // the cell's bounds rule many samples out before they are located and interpolated
                        if (shows != null && (shows[blk] & 1L << BlockBounds.cellBit(ci, cj, ck)) == 0) {
                            continue;
                        }
                        vol.locate(x, y, z, c);
                        v = vol.interpolate(c);
                        // the value alone rules most others out: no widget reaches it at its cell's largest gradient
                        float bound = levels != null ? GradientVolume.cellBound(reach[blk], levels[c.index]) : reach[blk];
                        if (!widgets.mayReach(v, bound)) {
                            continue;
                        }
                        gradient.interpolate(c, grad);
                    } else {
                        v = 0f;
                        grad[0] = 0f;
                        grad[1] = 0f;
                        grad[2] = 0f;
                    }
                } else if (cubic != null) {
                    v = cubic.sampleWithGradient(x, y, z, grad, cubicWork);
                } else {
                    v = vol.sampleNearestVoxel(x, y, z);
                    gradient.sampleNearestVoxel(x, y, z, grad);
                }
                float gm = magnitude(grad);
                float alpha = widgets.classify(v, gm, rgba);
                if (alpha <= 0f) {
                    continue;
                }
                alpha = fr.correctOpacity(alpha);
                float cr = rgba[0];
                float cg = rgba[1];
                float cb = rgba[2];
                if (shading) {
                    fr.lighting(grad[0], grad[1], grad[2], dirX, dirY, dirZ, light);
                    cr = cr * light[0] + light[1];
                    cg = cg * light[0] + light[1];
                    cb = cb * light[0] + light[1];
                }
                float weight = (1f - a) * alpha;
                r += weight * cr;
                g += weight * cg;
                b += weight * cb;
                a += weight;
                if (a >= stop) {
                    break march;
                }
            }
        }
        return Pixels.argb(r, g, b);
    }
}
