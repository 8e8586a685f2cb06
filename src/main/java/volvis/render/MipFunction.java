package volvis.render;

import volvis.volume.Volume;

/**
 * Maximum intensity projection: the largest sample along the ray, shown as grey over the volume's
 * range, or through the transfer function's colour at that value.
 */
final class MipFunction implements RayFunction {
    private final Frame f;
    private final Volume volume;
    private final float lo;
    private final float inv;

    MipFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.lo = volume.min();
        this.inv = volume.max() > volume.min() ? 1f / (volume.max() - volume.min()) : 0f;
    }

    @Override
    public int trace(Ray ray) {
        final Volume vol = volume;
        final boolean trilinear = f.trilinear;
        final float ceiling = vol.max();
        float max = Float.NEGATIVE_INFINITY;
        for (int s = 0; s < ray.samples; s++) {
            float x = ray.x0 + s * ray.dx;
            float y = ray.y0 + s * ray.dy;
            float z = ray.z0 + s * ray.dz;
            float v = trilinear ? vol.sampleTrilinearVoxel(x, y, z) : vol.sampleNearestVoxel(x, y, z);
            if (v > max) {
                max = v;
                if (v >= ceiling) {
                    break;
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
