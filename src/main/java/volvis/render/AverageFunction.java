package volvis.render;

import volvis.volume.BlockBounds;
import volvis.volume.Volume;

/**
 * Average intensity, a radiograph-like view without opacity: the mean along the ray through the volume,
 * (1/L) ∫ f dt over the ray's path of length L in the volume, by the trapezoid rule over the samples and the
 * path's two ends ({@link #mean}): a radiograph's line integral over the path length, so that the mean lies within the
 * volume's range whatever the ray's length, and goes through the colour map ({@link Frame#mapColour}).
 * With skipping on, a run of samples in a box of blocks that holds only exact zeros (its
 * {@link BlockBounds#magnitudePyramid} bound is 0) is counted but not sampled: adding 0 leaves a sum as
 * it is, so the image is the same bit for bit. Nothing else can be skipped exactly: every sample counts.
 */
final class AverageFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("average", "Average intensity", ModeDefinition.Colouring.COLOUR_MAP,
            ModeDefinition.Lighting.NONE, ModeDefinition.Skipping.VALUE_BOUNDS, ModeDefinition.Samples.ALONG_THE_RAY, AverageFunction::new);

    private final Frame f;
    private final Volume volume;
    /** Hands out the runs outside boxes of zeros (the whole ray when the frame does not skip). */
    private final BlockWalker walker;

    AverageFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.walker = BlockWalker.overBounds(volume, f.skipping ? f.sampleBounds().magnitudePyramid() : null);
    }

    /**
     * The mean over the ray's path from its entry to its exit, by the trapezoid rule on its samples and those two
     * points, from {@code sum}, the sum of its samples: the samples' mean within the path, less half the first and
     * last, plus the pieces before the first sample (the jitter's) and after the last (up to a step), each as the
     * mean of its ends. Exact for a field linear along the ray; without it the last piece was left out, and a
     * volume two voxels thick averaged to three quarters of its far face. A path of no length is its samples' mean.
     */
    private double mean(Ray ray, double sum) {
        float enter = f.sampleEntry(ray);
        float exit = f.sampleExit(ray);
        int n = ray.samples;
        double length = ray.exit - ray.entry;
        if (n == 0) {
            return 0.5 * ((double) enter + exit);
        }
        if (!(length > 0)) {
            return sum / n;
        }
        float first = f.sampleAt(ray, 0);
        float last = f.sampleAt(ray, n - 1);
        double inside = sum - 0.5 * ((double) first + last);
        double before = -ray.entry * 0.5 * ((double) enter + first);
        double after = (ray.exit - (n - 1)) * 0.5 * ((double) last + exit);
        return (inside + before + after) / length;
    }

    @Override
    public int trace(Ray ray) {
        final BlockWalker w = walker;
        // in double: a ray takes up to 10^5 samples, and a float sum would lose their last digits
        double sum = 0;
        w.start(ray);
        int end;
        while ((end = w.nextAbove(0f)) >= 0) {
            for (int s = w.first; s <= end; s++) {
                float x = ray.x0 + s * ray.dx;
                float y = ray.y0 + s * ray.dy;
                float z = ray.z0 + s * ray.dz;
                sum += f.sample(x, y, z);
            }
        }
        return f.mapColour((float) mean(ray, sum));
    }
}
