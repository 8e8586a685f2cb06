package volvis.render;

import java.util.Objects;
import java.util.regex.Pattern;

/**
 * Everything about one rendering mode, stated once, in the mode's own class beside its ray function:
 * its names, how it colours what it finds, whether it can be lit, how it passes over empty space and
 * what it samples. {@link RenderMode} registers each definition with one line, and the window (its
 * radio buttons, menus and keys), {@code render}, {@code bench}, {@code figure} and their help read a
 * mode from here alone: no other code names a mode.
 *
 * @param name        the command line's name: lower case letters, digits and '-'
 * @param displayName the window's name for it
 * @param colouring   where a pixel's colour comes from
 * @param lighting    whether Phong shading applies
 * @param skipping    how empty space is passed over when skipping is on
 * @param samples     along the whole ray, or on the slicer's plane
 * @param factory     makes the ray function of one thread for one frame
 */
public record ModeDefinition(String name, String displayName, Colouring colouring, Lighting lighting, Skipping skipping,
                             Samples samples, RayFunction.Factory factory) {
    private static final Pattern NAME = Pattern.compile("[a-z][a-z0-9-]*");

    /** Where a pixel's colour comes from. */
    public enum Colouring {
        /**
         * One value per ray (a sample, a maximum, a mean ...) through the settings' colour map over the
         * volume's value range; no transfer function.
         */
        COLOUR_MAP,
        /** Samples classified by the 1D transfer function and composited. */
        TRANSFER_FUNCTION_1D,
        /** Samples classified by Levoy's 2D transfer function (value and gradient magnitude) and composited; needs the gradient. */
        TRANSFER_FUNCTION_2D,
        /** Crossings of the settings' isovalues ({@link RenderSettings#isosurfaces}), each in its colour and opacity. */
        ISOSURFACES
    }

    /** Whether Phong shading applies. */
    public enum Lighting {
        /** Never lit: the shading setting is ignored. */
        NONE,
        /** Lit when the settings ask for shading (the gradient is then needed). */
        OPTIONAL,
        /** Always lit, whatever the shading setting (a surface without light has no shape); needs the gradient. */
        ALWAYS
    }

    /**
     * How the mode passes over space that cannot change its pixel, when skipping is on. Either way the
     * image is the same with skipping off (SkippingTest).
     */
    public enum Skipping {
        /** It does not skip. */
        NONE,
        /**
         * Runs through blocks that its transfer function (of {@link Colouring}) leaves transparent, or,
         * for isosurfaces, that no isovalue passes through, from the frame's {@link EmptyBlocks}.
         */
        TRANSPARENT_BLOCKS,
        /**
         * Runs through boxes of blocks whose value bounds show that no sample there can change the
         * running result (a maximum, a minimum); the ray function judges them itself.
         */
        VALUE_BOUNDS
    }

    /** What a ray samples. */
    public enum Samples {
        /** Samples every step along the ray through the volume. */
        ALONG_THE_RAY,
        /** One sample where the ray meets the slicer's plane ({@link RenderSettings#slice}). */
        ON_THE_SLICE
    }

    public ModeDefinition {
        Objects.requireNonNull(colouring, "colouring");
        Objects.requireNonNull(lighting, "lighting");
        Objects.requireNonNull(skipping, "skipping");
        Objects.requireNonNull(samples, "samples");
        Objects.requireNonNull(factory, "factory");
        if (name == null || !NAME.matcher(name).matches()) {
            throw new IllegalArgumentException("a mode's name must be lower case letters, digits and '-': " + name);
        }
        if (displayName == null || displayName.isBlank()) {
            throw new IllegalArgumentException("mode " + name + " needs a display name");
        }
        if (skipping == Skipping.TRANSPARENT_BLOCKS && colouring == Colouring.COLOUR_MAP) {
            throw new IllegalArgumentException("mode " + name + " skips transparent blocks but has no transfer function");
        }
    }

    /** True if the mode needs the gradient volume: for its transfer function, or to light its samples when {@code shading}. */
    public boolean needsGradient(boolean shading) {
        return colouring == Colouring.TRANSFER_FUNCTION_2D || lighting == Lighting.ALWAYS || (shading && lighting == Lighting.OPTIONAL);
    }
}
