package volvis.render;

import volvis.volume.BlockBounds;
import volvis.volume.Volume;

/**
 * Maximum intensity projection: the largest sample along the ray, through the colour map
 * ({@link Frame#mapColour}). With skipping on, a run of samples
 * in a box of blocks whose upper bound ({@link BlockBounds#upper(int)}) does not exceed the maximum so
 * far is passed over, none of its samples could raise the maximum; the coarsest such box of the pyramid
 * is taken, so that a ray crosses a large region below its maximum in one run. The ray first takes its
 * sample where the last ray had its maximum ({@link DepthHint}), so that the running maximum starts near
 * its end and more boxes are passed over. The ray's entry and exit points count as samples too ({@link Ray#entry}).
 */
final class MipFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("mip", "MIP", ModeDefinition.Colouring.COLOUR_MAP,
            ModeDefinition.Lighting.NONE, ModeDefinition.Skipping.VALUE_BOUNDS, ModeDefinition.Samples.ALONG_THE_RAY, MipFunction::new);

    private final Frame f;
    private final Volume volume;
    /** Hands out the runs that may exceed the maximum so far (the whole ray when the frame does not skip). */
    private final BlockWalker walker;
    /** Where the last ray had its maximum, with skipping on (without it the order would save nothing); else null. */
    private final DepthHint hint;

    /** The volume's minimum: the value of every sample {@link FirstHits} passes over. */
    private final float floor;

    MipFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.walker = BlockWalker.overBounds(volume, f.skipping ? f.sampleBounds().upperPyramid() : null);
        this.hint = f.skipping ? new DepthHint(f) : null;
        this.floor = f.volume.min();
    }

    @Override
    public int trace(Ray ray) {
        final float ceiling = f.sampleCeiling();
        final BlockWalker w = walker;
        // samples passed over by the rays' bounds (FirstHits) are the volume's minimum, exactly
        float max = ray.passedOver ? floor : Float.NEGATIVE_INFINITY;
        // the sample where the last ray had its maximum first (see DepthHint), when skipping can use it; only below
        // the ceiling: at or above it (trilinear rounding can pass the volume's maximum by an ulp) the march must
        // still stop at its own first such sample, as without the hint; and a NaN is passed over, as the march does
        int at = hint != null ? hint.sampleOf(ray) : -1;
        if (at >= 0) {
            float v = f.sampleAt(ray, at);
            if (v < ceiling && v > max) {
                max = v;
            } else {
                at = -1;
            }
        }
        w.start(ray);
        int end;
        march:
        while ((end = w.nextAbove(max)) >= 0) {
            for (int s = w.first; s <= end; s++) {
                float x = ray.x0 + s * ray.dx;
                float y = ray.y0 + s * ray.dy;
                float z = ray.z0 + s * ray.dz;
                float v = f.sample(x, y, z);
                if (v > max) {
                    max = v;
                    at = s;
                    if (v >= ceiling) {
                        break march;
                    }
                }
            }
        }
        if (max < ceiling) {
            // the entry and exit points, where the samples may have stepped over a face of the volume by up to a step;
            // compared as the march compares, so that a NaN (infinities of opposite signs blended) is passed over
            float enter = f.sampleEntry(ray);
            float exit = f.sampleExit(ray);
            max = enter > max ? enter : max;
            max = exit > max ? exit : max;
        }
        if (hint != null) {
            hint.record(ray, at);
        }
        return max == Float.NEGATIVE_INFINITY ? Pixels.argb(0, 0, 0) : f.mapColour(max);
    }
}
