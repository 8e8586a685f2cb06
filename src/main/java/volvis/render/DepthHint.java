package volvis.render;

/**
 * Where along its ray the last ray a thread traced found its extreme (MIP's maximum), for
 * the next ray to sample first. Neighbouring rays usually find theirs on the same structure at about the
 * same depth, so the next ray's own sample there starts its running extreme close to the final one, and
 * the walker passes over the boxes that cannot beat it from the ray's start instead of from wherever the
 * march first meets the structure. Exact: the sample is one of the ray's samples (index s, at the ray
 * functions' own expression x0 + s·dx), and the extreme of a set does not depend on the order its members
 * are looked at. One per ray function, so per thread.
 */
final class DepthHint {
    private final double step;
    private final double invStep;
    /** The world distance from the eye of the last extreme; NaN before any. */
    private double distance = Double.NaN;

    DepthHint(Frame f) {
        this.step = f.step;
        this.invStep = 1 / f.step;
    }

    /**
     * The index of {@code ray}'s sample nearest the last extreme's distance, counted from the ray's entry
     * ({@link Ray#tEnter}; with jitter the samples start a fraction of a step later, so the index may be one off
     * the nearest, which only orders the samples differently), or −1 if it has none there (or no hint yet).
     */
    int sampleOf(Ray ray) {
        double u = (distance - ray.tEnter) * invStep + 0.5;
        // NaN (no hint yet) fails the test too; the cast saturates
        if (!(u >= 0)) {
            return -1;
        }
        int s = (int) u;
        return s < ray.samples ? s : -1;
    }

    /** Records that {@code ray}'s extreme is its sample {@code s} (nothing if s < 0: the ray had no sample). */
    void record(Ray ray, int s) {
        if (s >= 0) {
            distance = ray.tEnter + s * step;
        }
    }
}
