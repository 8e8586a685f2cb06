package volvis.render;

import volvis.volume.Volume;

/**
 * Maximum intensity projection: the largest sample along the ray, shown as grey over the volume's
 * range, or through the transfer function's colour at that value. With skipping on, a run of samples
 * in a block whose upper bound ({@link volvis.volume.BlockBounds}) does not exceed the maximum so far is
 * passed over: none of its samples could raise the maximum.
 */
final class MipFunction implements RayFunction {
    private final Frame f;
    private final Volume volume;
    private final float lo;
    private final float inv;
    /** Null when the frame does not skip. */
    private final BlockWalker walker;
    private final float[] upper;

    MipFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.walker = f.skipping ? new BlockWalker(volume) : null;
        this.upper = f.skipping ? volume.blockBounds().upper() : null;
        this.lo = volume.min();
        this.inv = volume.max() > volume.min() ? 1f / (volume.max() - volume.min()) : 0f;
    }

    @Override
    public int trace(Ray ray) {
        final Volume vol = volume;
        final boolean trilinear = f.trilinear;
        final float ceiling = vol.max();
        final BlockWalker w = walker;
        final float[] hi = upper;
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
                w.next();
                if (w.block >= 0 && hi[w.block] <= max) {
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
        float grey = (max - lo) * inv;
        return Pixels.argb(grey, grey, grey);
    }
}
