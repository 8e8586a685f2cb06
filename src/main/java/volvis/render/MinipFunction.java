package volvis.render;

import volvis.volume.BlockBounds;
import volvis.volume.Volume;

/**
 * Minimum intensity projection: the smallest sample along the ray, through the colour map
 * ({@link Frame#mapColour}); it shows what is darkest along the ray, such as air in airways. With
 * skipping on, a run of samples in a box of blocks whose lower bound is at or above the minimum so far
 * is passed over, since none of its samples could lower it: the walker keeps the running maximum of
 * −v against the negated lower bounds ({@link BlockBounds#negatedLowerPyramid}), negation being exact. The ray's
 * entry and exit points count as samples too ({@link Ray#entry}).
 */
final class MinipFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("minip", "MinIP", ModeDefinition.Colouring.COLOUR_MAP,
            ModeDefinition.Lighting.NONE, ModeDefinition.Skipping.VALUE_BOUNDS, ModeDefinition.Samples.ALONG_THE_RAY, MinipFunction::new);

    private final Frame f;
    private final Volume volume;
    /** Hands out the runs that may go below the minimum so far (the whole ray when the frame does not skip). */
    private final BlockWalker walker;

    MinipFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.walker = BlockWalker.overBounds(volume, f.skipping ? f.sampleBounds().negatedLowerPyramid() : null);
    }

    @Override
    public int trace(Ray ray) {
        final float floor = f.sampleFloor();
        final BlockWalker w = walker;
        float min = Float.POSITIVE_INFINITY;
        w.start(ray);
        int end;
        march:
        while ((end = w.nextAbove(-min)) >= 0) {
            for (int s = w.first; s <= end; s++) {
                float x = ray.x0 + s * ray.dx;
                float y = ray.y0 + s * ray.dy;
                float z = ray.z0 + s * ray.dz;
                float v = f.sample(x, y, z);
                if (v < min) {
                    min = v;
                    if (v <= floor) {
                        break march;
                    }
                }
            }
        }
        if (min > floor) {
            // the entry and exit points, where the samples may have stepped over a face of the volume by up to a step;
            // compared as the march compares, so that a NaN (infinities of opposite signs blended) is passed over
            float enter = f.sampleEntry(ray);
            float exit = f.sampleExit(ray);
            min = enter < min ? enter : min;
            min = exit < min ? exit : min;
        }
        return min == Float.POSITIVE_INFINITY ? Pixels.argb(0, 0, 0) : f.mapColour(min);
    }
}
