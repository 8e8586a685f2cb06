package volvis.render;

import volvis.volume.BlockBounds;
import volvis.volume.Volume;

/**
 * Maximum intensity projection: the largest sample along the ray, shown as grey over the volume's
 * range ({@link Frame#greyLo}), or through the transfer function's colour at that value. With skipping on, a run of samples
 * in a box of blocks whose upper bound ({@link BlockBounds#upper(int)}) does not exceed the maximum so
 * far is passed over, none of its samples could raise the maximum; the coarsest such box of the pyramid
 * is taken, so that a ray crosses a large region below its maximum in one run.
 */
final class MipFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("mip", "MIP", ModeDefinition.Colouring.COLOUR_MAP,
            ModeDefinition.Lighting.NONE, ModeDefinition.Skipping.VALUE_BOUNDS, ModeDefinition.Samples.ALONG_THE_RAY, MipFunction::new);

    private final Frame f;
    private final Volume volume;
    /** Null when the frame does not skip. */
    private final BlockWalker walker;
    /** The pyramid of upper bounds, and each level's boxes along x and y. */
    private final float[][] upper;
    private final int[] levelX;
    private final int[] levelY;

    MipFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.walker = f.skipping ? new BlockWalker(volume) : null;
        if (f.skipping) {
            BlockBounds bb = volume.blockBounds();
            int levels = bb.levels();
            this.upper = new float[levels][];
            this.levelX = new int[levels];
            this.levelY = new int[levels];
            for (int l = 0; l < levels; l++) {
                upper[l] = bb.upper(l);
                levelX[l] = bb.levelBlocksX(l);
                levelY[l] = bb.levelBlocksY(l);
            }
        } else {
            this.upper = null;
            this.levelX = null;
            this.levelY = null;
        }
    }

    @Override
    public int trace(Ray ray) {
        final Volume vol = volume;
        final boolean trilinear = f.trilinear;
        final float ceiling = vol.max();
        final BlockWalker w = walker;
        final float[][] up = upper;
        final float[] hi = up != null ? up[0] : null;
        final int levels = up != null ? up.length : 0;
        final int samples = ray.samples;
        float max = Float.NEGATIVE_INFINITY;
        if (w != null) {
            w.start(ray);
        }
        int s = 0;
        march:
        while (s < samples) {
            int end = samples - 1;
            if (w != null) {
                int blk = w.locate();
                if (blk < 0) {
                    w.single();
                } else if (hi[blk] > max) {
                    w.runInLevel(0);
                } else {
                    // the coarsest box around the block that stays below the maximum
                    int l = 1;
                    while (l < levels
                            && up[l][(w.bx >> l) + levelX[l] * ((w.by >> l) + levelY[l] * (w.bz >> l))] <= max) {
                        l++;
                    }
                    w.runInLevel(l - 1);
                    s = w.last + 1;
                    continue;
                }
                end = w.last;
            }
            for (; s <= end; s++) {
                float x = ray.x0 + s * ray.dx;
                float y = ray.y0 + s * ray.dy;
                float z = ray.z0 + s * ray.dz;
                float v = trilinear ? vol.sampleTrilinearVoxel(x, y, z) : vol.sampleNearestVoxel(x, y, z);
                if (v > max) {
                    max = v;
                    if (v >= ceiling) {
                        break march;
                    }
                }
            }
        }
        if (max == Float.NEGATIVE_INFINITY) {
            return Pixels.argb(0, 0, 0);
        }
        if (f.settings.colourSlicerAndMip()) {
            int i = f.lutIndex(max);
            return Pixels.argb(f.lutR[i], f.lutG[i], f.lutB[i]);
        }
        float grey = (max - f.greyLo) * f.greyScale;
        return Pixels.argb(grey, grey, grey);
    }
}
