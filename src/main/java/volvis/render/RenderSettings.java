package volvis.render;

/**
 * Everything about how a frame is traced, apart from the scene and the camera. Immutable; made with
 * {@link #builder()} and changed copies with {@link #toBuilder()}.
 *
 * @param step             sample distance in world units along each ray; 0 means half the smallest voxel spacing, or the least step that renders the volume where that is more (Frame#step)
 * @param jitter           fraction of a step by which each ray's start is shifted, from a fixed hash of the
 *                         pixel and {@code seed}; 0 turns it off
 * @param earlyTermination accumulated opacity at which compositing stops
 * @param interactive      trace every {@code jump}-th pixel in x and y and interpolate the rest
 * @param jump             the k of interactive mode ("resolution jumps"), at least 1
 * @param interactiveStepFactor the step is multiplied by this in interactive mode
 * @param colourMap        the colours of the modes that map one value per ray ({@link RenderMode#usesColourMap})
 * @param legend           whether whoever shows the frame draws a colour legend for it (with a mode that uses
 *                         the colour map); the renderer itself does not read it
 * @param window           the values at the colour map's two ends ({@link ColourWindow#AUTO}: chosen from the data)
 * @param slice            the slicer's plane
 * @param isosurfaces      the isosurface mode's surfaces; empty means one opaque white surface at the middle of the
 *                         volume's value range ({@link Frame})
 * @param crop             the part of the volume drawn, in every mode
 * @param clip             a plane whose far side is not drawn, in every mode
 */
public record RenderSettings(RenderMode mode, Interpolation interpolation, double step, boolean shading, Phong phong,
                             double jitter, double earlyTermination, boolean interactive, int jump,
                             double interactiveStepFactor, ColourMap colourMap, ColourWindow window, boolean legend, long seed, Slice slice,
                             java.util.List<Isosurface> isosurfaces, CropBox crop, ClipPlane clip) {
    public RenderSettings {
        if (mode == null || interpolation == null || phong == null || colourMap == null || window == null || slice == null
                || isosurfaces == null || crop == null || clip == null) {
            throw new IllegalArgumentException("mode, interpolation, phong, colour map, window, slice, isosurfaces, crop box and clipping plane are required");
        }
        isosurfaces = java.util.List.copyOf(isosurfaces);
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

    /** Compositing, trilinear, default step, shading off, no jitter, termination at 0.99, k = 3, grey over a window from the data, no legend. */
    public static RenderSettings defaults() {
        return builder().build();
    }

    /** A builder holding {@link #defaults()}. */
    public static Builder builder() {
        return new Builder();
    }

    /** A builder holding these settings, to change some of them: {@code s.toBuilder().step(0.5).build()}. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /**
     * Settings being put together; {@link #build} checks them (the record's constructor). Each setter
     * changes only what it names, so no copy has to restate the fields it keeps.
     */
    public static final class Builder {
        private RenderMode mode = RenderMode.COMPOSITE;
        private Interpolation interpolation = Interpolation.TRILINEAR;
        private double step;
        private boolean shading;
        private Phong phong = Phong.DEFAULT;
        private double jitter;
        private double earlyTermination = 0.99;
        private boolean interactive;
        private int jump = 3;
        private double interactiveStepFactor = 1;
        private ColourMap colourMap = ColourMap.GREY;
        private ColourWindow window = ColourWindow.AUTO;
        private boolean legend;
        private long seed = 1;
        private Slice slice = Slice.CENTRE;
        private java.util.List<Isosurface> isosurfaces = java.util.List.of();
        private CropBox crop = CropBox.FULL;
        private ClipPlane clip = ClipPlane.NONE;

        private Builder() {
        }

        private Builder(RenderSettings s) {
            mode = s.mode;
            interpolation = s.interpolation;
            step = s.step;
            shading = s.shading;
            phong = s.phong;
            jitter = s.jitter;
            earlyTermination = s.earlyTermination;
            interactive = s.interactive;
            jump = s.jump;
            interactiveStepFactor = s.interactiveStepFactor;
            colourMap = s.colourMap;
            window = s.window;
            legend = s.legend;
            seed = s.seed;
            slice = s.slice;
            isosurfaces = s.isosurfaces;
            crop = s.crop;
            clip = s.clip;
        }

        public Builder mode(RenderMode m) {
            mode = m;
            return this;
        }

        public Builder interpolation(Interpolation i) {
            interpolation = i;
            return this;
        }

        public Builder step(double s) {
            step = s;
            return this;
        }

        public Builder shading(boolean on) {
            shading = on;
            return this;
        }

        public Builder phong(Phong p) {
            phong = p;
            return this;
        }

        public Builder jitter(double j) {
            jitter = j;
            return this;
        }

        public Builder earlyTermination(double t) {
            earlyTermination = t;
            return this;
        }

        public Builder interactive(boolean on) {
            interactive = on;
            return this;
        }

        public Builder jump(int k) {
            jump = k;
            return this;
        }

        public Builder interactiveStepFactor(double f) {
            interactiveStepFactor = f;
            return this;
        }

        public Builder colourMap(ColourMap m) {
            colourMap = m;
            return this;
        }

        /** The values at the colour map's ends ({@link ColourWindow#AUTO}: chosen from the data). */
        public Builder window(ColourWindow w) {
            window = w;
            return this;
        }

        public Builder legend(boolean on) {
            legend = on;
            return this;
        }

        public Builder seed(long s) {
            seed = s;
            return this;
        }

        public Builder slice(Slice s) {
            slice = s;
            return this;
        }

        /** The isosurface mode's surfaces (empty: the default, one at the middle of the value range). */
        public Builder isosurfaces(java.util.List<Isosurface> list) {
            isosurfaces = list;
            return this;
        }

        public Builder crop(CropBox c) {
            crop = c;
            return this;
        }

        public Builder clip(ClipPlane c) {
            clip = c;
            return this;
        }

        /** The settings, checked; throws IllegalArgumentException naming what is out of range. */
        public RenderSettings build() {
            return new RenderSettings(mode, interpolation, step, shading, phong, jitter, earlyTermination, interactive, jump,
                    interactiveStepFactor, colourMap, window, legend, seed, slice, isosurfaces, crop, clip);
        }
    }

    /** True if this frame needs the gradient volume. */
    public boolean needsGradient() {
        return mode.definition().needsGradient(shading);
    }

    /** The grid plane (x, y or z) the slicer shows, or null: another mode, or the view-aligned plane. */
    public Slice.Axis slicerGridPlane() {
        return mode == RenderMode.SLICER && slice.axis() != Slice.Axis.VIEW ? slice.axis() : null;
    }
}
