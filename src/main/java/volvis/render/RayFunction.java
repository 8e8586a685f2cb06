package volvis.render;

/**
 * Integrates one ray into one pixel. An implementation is made once per frame and per thread
 * ({@link Factory}), holds that thread's scratch state, and is called for each ray of the thread's
 * tiles; {@link #trace} must allocate nothing.
 */
public interface RayFunction {
    /** Makes the ray function of one thread for one frame. */
    @FunctionalInterface
    interface Factory {
        RayFunction create(Frame frame);
    }

    /**
     * Traces {@code ray} (which the renderer has clipped to the volume) and returns the pixel's colour
     * as opaque ARGB, composited over the black background.
     */
    int trace(Ray ray);
}
