package volvis.render;

/**
 * Everything about how a frame is traced, apart from the scene and the camera. Immutable; the
 * {@code with...} methods return changed copies.
 *
 * @param step             sample distance in world units along each ray; 0 means half the smallest voxel spacing
 * @param jitter           fraction of a step by which each ray's start is shifted, from a fixed hash of the
 *                         pixel and {@code seed}; 0 turns it off
 * @param earlyTermination accumulated opacity at which compositing stops
 * @param interactive      trace every {@code jump}-th pixel in x and y and interpolate the rest
 * @param jump             the k of interactive mode ("resolution jumps"), at least 1
 * @param interactiveStepFactor the step is multiplied by this in interactive mode
 * @param colourSlicerAndMip show the slicer and MIP through the 1D transfer function's colours instead of grey
 * @param slice            the slicer's plane
 */
public record RenderSettings(RenderMode mode, Interpolation interpolation, double step, boolean shading, Phong phong,
                             double jitter, double earlyTermination, boolean interactive, int jump,
                             double interactiveStepFactor, boolean colourSlicerAndMip, long seed, Slice slice) {
    public RenderSettings {
        if (mode == null || interpolation == null || phong == null || slice == null) {
            throw new IllegalArgumentException("mode, interpolation, phong and slice are required");
        }
        if (!(step >= 0) || Double.isInfinite(step)) {
            throw new IllegalArgumentException("step must be positive (or 0 for the default): " + step);
        }
        if (!(jitter >= 0 && jitter <= 1)) {
            throw new IllegalArgumentException("jitter must lie in [0, 1]: " + jitter);
        }
        if (!(earlyTermination > 0 && earlyTermination <= 1)) {
            throw new IllegalArgumentException("early termination threshold must lie in (0, 1]: " + earlyTermination);
        }
        if (jump < 1) {
            throw new IllegalArgumentException("resolution jump must be at least 1: " + jump);
        }
        if (!(interactiveStepFactor >= 1) || Double.isInfinite(interactiveStepFactor)) {
            throw new IllegalArgumentException("interactive step factor must be at least 1: " + interactiveStepFactor);
        }
    }

    /** Compositing, trilinear, default step, shading off, no jitter, termination at 0.99, k = 3. */
    public static RenderSettings defaults() {
        return new RenderSettings(RenderMode.COMPOSITE, Interpolation.TRILINEAR, 0, false, Phong.DEFAULT, 0, 0.99,
                false, 3, 1, false, 1, Slice.CENTRE);
    }

    public RenderSettings withMode(RenderMode m) {
        return new RenderSettings(m, interpolation, step, shading, phong, jitter, earlyTermination, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withInterpolation(Interpolation i) {
        return new RenderSettings(mode, i, step, shading, phong, jitter, earlyTermination, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withStep(double s) {
        return new RenderSettings(mode, interpolation, s, shading, phong, jitter, earlyTermination, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withShading(boolean on) {
        return new RenderSettings(mode, interpolation, step, on, phong, jitter, earlyTermination, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withPhong(Phong p) {
        return new RenderSettings(mode, interpolation, step, shading, p, jitter, earlyTermination, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withJitter(double j) {
        return new RenderSettings(mode, interpolation, step, shading, phong, j, earlyTermination, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withEarlyTermination(double t) {
        return new RenderSettings(mode, interpolation, step, shading, phong, jitter, t, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withInteractive(boolean on) {
        return new RenderSettings(mode, interpolation, step, shading, phong, jitter, earlyTermination, on, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withJump(int k) {
        return new RenderSettings(mode, interpolation, step, shading, phong, jitter, earlyTermination, interactive, k,
                interactiveStepFactor, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withInteractiveStepFactor(double f) {
        return new RenderSettings(mode, interpolation, step, shading, phong, jitter, earlyTermination, interactive, jump,
                f, colourSlicerAndMip, seed, slice);
    }

    public RenderSettings withColourSlicerAndMip(boolean on) {
        return new RenderSettings(mode, interpolation, step, shading, phong, jitter, earlyTermination, interactive, jump,
                interactiveStepFactor, on, seed, slice);
    }

    public RenderSettings withSlice(Slice s) {
        return new RenderSettings(mode, interpolation, step, shading, phong, jitter, earlyTermination, interactive, jump,
                interactiveStepFactor, colourSlicerAndMip, seed, s);
    }

    /** True if this frame needs the gradient volume. */
    public boolean needsGradient() {
        return mode.needsGradient() || (shading && (mode == RenderMode.COMPOSITE || mode == RenderMode.TF2D));
    }
}
