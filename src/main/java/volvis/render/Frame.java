package volvis.render;

import java.util.function.BooleanSupplier;

import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.BlockBounds;
import volvis.volume.GradientVolume;
import volvis.volume.TricubicVolume;
import volvis.volume.Volume;

/**
 * The per-frame state shared by all threads of one render: the scene reduced to arrays (lookup
 * tables with opacity already corrected for the step, packed 2D widgets), the camera and settings.
 * Immutable once built.
 */
public final class Frame {
    static final int SPECULAR_TABLE_SIZE = 1024;
    /**
     * The most samples a ray may take: a step so small that a ray across the volume's box would take
     * more is refused. 1e5 samples per ray is already about a minute for a 512² image on two cores,
     * and the sample count must stay far from int overflow.
     */
    public static final int MAX_SAMPLES_PER_RAY = 100_000;
    /**
     * Shading fades in over gradient magnitudes from 0 to this fraction of the volume's largest: a
     * weaker gradient's direction is mostly noise (and quantisation), so such a sample is lit as a face
     * towards the light with no highlight (k_a + k_d), by a weight that grows linearly with the magnitude.
     */
    static final float SHADING_FADE = 0.01f;

    final Volume volume;
    final GradientVolume gradient;
    final Camera camera;
    final RenderSettings settings;
    final int width;
    final int height;
    final double step;
    final boolean trilinear;
    /**
     * The tricubic reconstruction for {@link Interpolation#CUBIC_BSPLINE} and {@link Interpolation#CATMULL_ROM}
     * (value and gradient then both come from it), else null; ray functions test it once per sample, a
     * predictable branch, not a dispatch.
     */
    final TricubicVolume cubic;
    final boolean shading;
    /** The 1D transfer function's table; its index maps a value to an entry of the lut arrays. */
    final TransferFunction.Table table;
    final float[] lutR;
    final float[] lutG;
    final float[] lutB;
    /** Opacity per table entry, corrected for {@link #step}. */
    final float[] lutAlpha;
    /** Opacity per table entry, uncorrected (the slicer shows one sample). */
    final float[] lutAlphaRaw;
    final TransferFunction2D.Packed widgets;
    final float ambient;
    final float diffuse;
    final float specular;
    /** (N·V)^n at N·V = i / (SPECULAR_TABLE_SIZE − 1). */
    final float[] specularTable;
    /** 1 / the volume's largest gradient magnitude (0 without gradients or for a constant volume). */
    final float invMaxGradient;
    /** 1 / {@link #SHADING_FADE}: the fade weight is min(1, |∇f| / max |∇f| · this). */
    final float invFade;
    /** The colour map of the modes that map one value per ray. */
    final ColourMap colourMap;
    /** Where a value lies in the colour map: t = (v − mapLo) · mapScale, over {@link ColourMap#window(Volume, RenderSettings)}. */
    final float mapLo;
    final float mapScale;
    final float earlyTermination;
    /**
     * a' = 1 − (1 − a)^step (opacity per world unit) at a = i / {@link #OPACITY_TABLE_STEPS}, for i = 0 .. steps (one entry
     * more, so that linear interpolation between entries needs no end test): the 2D mode's opacity
     * correction without a power per sample.
     */
    final float[] opacityTable;
    /** The intervals at the top of {@link #opacityTable} (opacities from 0.996) where {@link #correctOpacity} computes. */
    static final int EXACT_TOP = 16;
    /** step / u, the exponent of the opacity correction ({@link #correctOpacity}). */
    private final double opacitySteps;
    static final int OPACITY_TABLE_STEPS = 4096;
    /** Whether ray functions may pass over blocks that cannot change the pixel (as their mode's {@link ModeDefinition.Skipping} says). */
    final boolean skipping;
    /**
     * Blocks the mode's transfer function (1D or 2D) leaves transparent, for a mode that skips
     * {@link ModeDefinition.Skipping#TRANSPARENT_BLOCKS} with skipping on; else null.
     * Held with its key, so the next frame can reuse it.
     */
    final EmptyBlocks emptyBlocks;
    /**
     * The isosurface mode's isovalues in ascending order (the settings' surfaces, or one at the middle of
     * the volume's range), with each one's colour and opacity at the same index.
     */
    final float[] isoValues;
    final float[] isoR;
    final float[] isoG;
    final float[] isoB;
    final float[] isoAlpha;

    /** A frame that skips no blocks. */
    Frame(Scene scene, Camera camera, RenderSettings settings, int width, int height) {
        this(scene, camera, settings, width, height, false, null);
    }

    /** {@link #Frame(Scene, Camera, RenderSettings, int, int, boolean, EmptyBlocks, BooleanSupplier)}, never superseded. */
    Frame(Scene scene, Camera camera, RenderSettings settings, int width, int height, boolean skipping,
          EmptyBlocks previous) {
        this(scene, camera, settings, width, height, skipping, previous, () -> false);
    }

    /**
     * A frame that, with {@code skipping}, passes over blocks that cannot contribute; {@code previous}
     * (may be null) is the last frame's {@link EmptyBlocks}, reused if it still applies. Building the 2D
     * function's cell masks stops with {@link java.util.concurrent.CancellationException} once {@code superseded}
     * says so (a newer render has started).
     */
    Frame(Scene scene, Camera camera, RenderSettings settings, int width, int height, boolean skipping,
          EmptyBlocks previous, BooleanSupplier superseded) {
        this.volume = scene.volume();
        this.gradient = scene.gradient();
        // rays march in the grid's own frame, where it is axis aligned (a rigid motion: lengths and shading unchanged)
        this.camera = camera.inFrameOf(volume.grid());
        this.settings = settings;
        this.width = width;
        this.height = height;
        this.step = step(volume, settings);
        checkStep(volume, step);
        this.trilinear = settings.interpolation() == Interpolation.TRILINEAR;
        var kernel = settings.interpolation().kernel();
        this.cubic = kernel != null ? volume.tricubic(kernel) : null;
        this.shading = settings.shading() && settings.mode().shades();
        TransferFunction.Table t = scene.transferFunction().table();
        this.table = t;
        this.lutR = t.r;
        this.lutG = t.g;
        this.lutB = t.b;
        this.lutAlphaRaw = t.a;
        // opacities are per unit distance (DESIGN.md); the scene says how long a unit is
        double steps = step / scene.opacityUnit();
        this.opacitySteps = steps;
        this.lutAlpha = t.opacityForStep(steps);
        this.widgets = scene.transferFunction2D().pack();
        Phong p = settings.phong();
        this.ambient = (float) p.ambient();
        this.diffuse = (float) p.diffuse();
        this.specular = (float) p.specular();
        this.specularTable = p.specularTable(SPECULAR_TABLE_SIZE);
        float maxGradient = gradient != null ? gradient.maxMagnitude() : 0f;
        this.invMaxGradient = maxGradient > 0 ? 1f / maxGradient : 0f;
        this.invFade = 1f / SHADING_FADE;
        this.colourMap = settings.colourMap();
        float[] window = ColourMap.window(volume, settings);
        this.mapLo = window[0];
        this.mapScale = 1f / (window[1] - window[0]);
        this.earlyTermination = (float) settings.earlyTermination();
        this.opacityTable = new float[OPACITY_TABLE_STEPS + 2];
        for (int i = 0; i < opacityTable.length; i++) {
            opacityTable[i] = (float) (1 - Math.pow(Math.max(0, 1 - i / (double) OPACITY_TABLE_STEPS), steps));
        }
        java.util.List<Isosurface> surfaces = new java.util.ArrayList<>(settings.isosurfaces().isEmpty()
                ? java.util.List.of(Isosurface.at(0.5 * ((double) volume.min() + volume.max()))) : settings.isosurfaces());
        // a surface of opacity 0 (as the float the ray loops use) never shows: it is not sought, nor are its blocks
        // kept from skipping
        surfaces.removeIf(iso -> !((float) iso.opacity() > 0f));
        surfaces.sort(java.util.Comparator.comparingDouble(Isosurface::value));
        int n = surfaces.size();
        this.isoValues = new float[n];
        this.isoR = new float[n];
        this.isoG = new float[n];
        this.isoB = new float[n];
        this.isoAlpha = new float[n];
        for (int j = 0; j < n; j++) {
            Isosurface iso = surfaces.get(j);
            isoValues[j] = (float) iso.value();
            isoR[j] = (float) iso.red();
            isoG[j] = (float) iso.green();
            isoB[j] = (float) iso.blue();
            isoAlpha[j] = (float) iso.opacity();
        }
        this.skipping = skipping;
        ModeDefinition mode = settings.mode().definition();
        boolean transparentBlocks = skipping && mode.skipping() == ModeDefinition.Skipping.TRANSPARENT_BLOCKS;
        if (transparentBlocks && mode.colouring() == ModeDefinition.Colouring.TRANSFER_FUNCTION_1D) {
            var bounds = sampleBounds();
            this.emptyBlocks = previous != null && previous.isFor(bounds, t, lutAlpha)
                    ? previous : EmptyBlocks.of(bounds, t, lutAlpha);
        } else if (transparentBlocks && mode.colouring() == ModeDefinition.Colouring.TRANSFER_FUNCTION_2D && gradient != null) {
            var bounds = sampleBounds();
            float[] g = cubic != null ? cubic.blockMaxGradient() : gradient.blockMaxMagnitude();
            // the cells' masks, for trilinear samples, cost a pass over the occupied blocks' cells (some 30 ms on
            // mni-t1's 8.7 M voxels): a full-quality frame builds them, the interactive frames of a widget's drag do not
            byte[] levels = trilinear && !settings.interactive() ? gradient.cellLevels() : null;
            this.emptyBlocks = previous != null && previous.isFor2D(bounds, g, widgets) && (previous.cells != null || levels == null)
                    ? previous : EmptyBlocks.of2D(bounds, g, widgets, levels != null ? volume : null, levels, superseded);
        } else if (transparentBlocks && mode.colouring() == ModeDefinition.Colouring.ISOSURFACES) {
            // the filter's own bounds: a cubic one reaches further and overshoots
            var bounds = sampleBounds();
            this.emptyBlocks = previous != null && previous.isForIsovalues(bounds, isoValues)
                    ? previous : EmptyBlocks.ofIsovalues(bounds, isoValues);
        } else {
            this.emptyBlocks = null;
        }
        if (settings.needsGradient() && gradient == null) {
            throw new IllegalArgumentException("this frame needs the gradient volume, and the scene has none");
        }
    }

    /**
     * Bounds on this frame's samples per block: the volume's (the trilinear footprint, which holds for
     * nearest too) or, for a cubic filter, the tricubic reconstruction's (its footprint and overshoot).
     */
    BlockBounds sampleBounds() {
        return cubic != null ? cubic.blockBounds() : volume.blockBounds();
    }

    /** The largest value a sample can take: the volume's maximum, or above it where a cubic filter overshoots. */
    float sampleCeiling() {
        if (cubic == null) {
            return volume.max();
        }
        float[][] p = cubic.blockBounds().upperPyramid();
        return p[p.length - 1][0];
    }

    /** The smallest value a sample can take ({@link #sampleCeiling} mirrored). */
    float sampleFloor() {
        if (cubic == null) {
            return volume.min();
        }
        float[][] p = cubic.blockBounds().negatedLowerPyramid();
        return -p[p.length - 1][0];
    }

    /** The sample at voxel coordinates (x, y, z) with this frame's filter. */
    float sample(float x, float y, float z) {
        if (trilinear) {
            return volume.sampleTrilinearVoxel(x, y, z);
        }
        return cubic != null ? cubic.sample(x, y, z) : volume.sampleNearestVoxel(x, y, z);
    }

    /** The sample at point {@code s} of ray {@code r}, in sample numbers (fractional between samples), with this frame's filter. */
    float sampleAt(Ray r, float s) {
        return sample(r.x0 + s * r.dx, r.y0 + s * r.dy, r.z0 + s * r.dz);
    }

    /** The sample at the ray's entry point ({@link Ray#entryX}: held inside its box), with this frame's filter. */
    float sampleEntry(Ray r) {
        return sample(r.entryX, r.entryY, r.entryZ);
    }

    /** The sample at the ray's exit point ({@link Ray#exitX}: held inside its box), with this frame's filter. */
    float sampleExit(Ray r) {
        return sample(r.exitX, r.exitY, r.exitZ);
    }

    /**
     * Refuses a step with which a ray across the volume's box (its diagonal, the longest ray) would take
     * more than {@link #MAX_SAMPLES_PER_RAY} samples.
     */
    static void checkStep(Volume v, double step) {
        double diagonal = diagonal(v);
        double samples = diagonal / step + 1;
        if (!(samples <= MAX_SAMPLES_PER_RAY)) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "step %.3g is too small for the volume: a ray across it (%.4g world units) would take %.3g samples, more than %d;"
                            + " use a step of at least %s", step, diagonal, samples, MAX_SAMPLES_PER_RAY, upTo3Digits(leastStep(v))));
        }
    }

    /**
     * The step of a frame of {@code v} with {@code settings}: the settings' own, or by default half the smallest
     * spacing, but no less than {@link #leastStep} (a volume whose spacings differ by thousands of times, where
     * half the smallest would take too many samples along the longest axis); times the interactive factor.
     */
    static double step(Volume v, RenderSettings settings) {
        double base = baseStep(v, settings);
        return settings.interactive() ? base * settings.interactiveStepFactor() : base;
    }

    /** {@link #step} before an interactive frame's factor. */
    private static double baseStep(Volume v, RenderSettings settings) {
        return settings.step() > 0 ? settings.step() : defaultStep(v);
    }

    /** The step when the settings give none: half the smallest spacing, but no less than {@link #leastStep}. */
    static double defaultStep(Volume v) {
        double[] s = v.spacing();
        return Math.max(0.5 * Math.min(s[0], Math.min(s[1], s[2])), leastStep(v));
    }

    /** {@code x} > 0 to three significant digits, rounded up: a step the message names renders. */
    static String upTo3Digits(double x) {
        return java.math.BigDecimal.valueOf(x).round(new java.math.MathContext(3, java.math.RoundingMode.UP)).stripTrailingZeros().toPlainString();
    }

    /**
     * A step {@link #checkStep} allows for {@code v}, within a thousandth of the least: its diagonal in
     * {@link #MAX_SAMPLES_PER_RAY} − 1 steps, that thousandth up, so that rounding does not take it below (the
     * message names it rounded up, {@link #upTo3Digits}).
     */
    static double leastStep(Volume v) {
        return 1.001 * diagonal(v) / (MAX_SAMPLES_PER_RAY - 1);
    }

    private static double diagonal(Volume v) {
        double[] e = v.extent();
        return Math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    }

    /**
     * The step-corrected opacity for a 2D-classified opacity {@code a} in [0, 1], 1 − (1 − a)^(step / u): interpolated
     * in {@link #opacityTable}, except in its last {@link #EXACT_TOP} intervals, where for a step below the unit the
     * curve rises to 1 with an infinite slope and a chord is off by up to half (0.54 at a = 0.99999, a step of a
     * twentieth of the unit): there it is computed. Elsewhere within 1e-4 (FrameStepTest).
     */
    float correctOpacity(float a) {
        float x = a * OPACITY_TABLE_STEPS;
        int i = (int) x;
        if (i >= OPACITY_TABLE_STEPS - EXACT_TOP) {
            return (float) (1 - Math.pow(Math.max(0, 1 - (double) a), opacitySteps));
        }
        float lo = opacityTable[i];
        return lo + (x - i) * (opacityTable[i + 1] - lo);
    }

    /**
     * The pixel of a mode that colours one value per ray ({@link ModeDefinition.Colouring#COLOUR_MAP}):
     * {@code v} through the colour map over the volume's range ({@link #mapLo}), or in the 1D transfer
     * function's colour. Once per ray, not per sample.
     */
    int mapColour(float v) {
        if (colourMap == ColourMap.TRANSFER_FUNCTION) {
            int i = lutIndex(v);
            return Pixels.argb(lutR[i], lutG[i], lutB[i]);
        }
        return colourMap.argb((v - mapLo) * mapScale);
    }

    /** Index into the 1D lookup table for value {@code v}. */
    int lutIndex(float v) {
        return table.index(v);
    }

    /**
     * Lights a sample with gradient (gx, gy, gz) seen along unit world direction (dirX, dirY, dirZ), by
     * DESIGN.md's rule: the light at the eye (L = V = −dir), two-sided, Blinn-Phong's lobe (N·H)^n, which
     * for L = V is (N·V)^n; faded by the gradient magnitude towards k_a + k_d where the gradient is too
     * weak to give a normal. With w = min(1, |∇f| / (SHADING_FADE · max |∇f|)) and c = |N·L|, writes
     * {k_a + k_d (w c + 1 − w), w k_s c^n} into {@code dest}: a colour C is lit as C · dest[0] + dest[1].
     * Continuous in the gradient (at |∇f| = 0 the normal's direction has weight 0) and never above a face
     * towards the light, k_a + k_d + k_s.
     */
    void lighting(float gx, float gy, float gz, float dirX, float dirY, float dirZ, float[] dest) {
        // relative to the largest magnitude, so that no square overflows, whatever the data's units
        float x = gx * invMaxGradient;
        float y = gy * invMaxGradient;
        float z = gz * invMaxGradient;
        float m = (float) Math.sqrt(x * x + y * y + z * z);
        // no branch for a zero gradient: the dot product is then 0 too, and the weight w is 0
        float c = Math.abs(x * dirX + y * dirY + z * dirZ) / Math.max(m, Float.MIN_NORMAL);
        light(c, Math.min(1f, m * invFade), dest);
    }

    /**
     * Lights a surface of unit normal (nx, ny, nz), such as a face that a crop opens, as {@link #lighting}
     * lights a strong gradient (no fade).
     */
    void lightingUnit(float nx, float ny, float nz, float dirX, float dirY, float dirZ, float[] dest) {
        light(Math.abs(nx * dirX + ny * dirY + nz * dirZ), 1f, dest);
    }

    /** {k_a + k_d (w c + 1 − w), w k_s c^n} into {@code dest}, for c = |N·L| and fade weight w. */
    private void light(float c, float w, float[] dest) {
        // an integer clamp, not a branch: c may round a little above 1
        int entry = Math.min((int) (c * (SPECULAR_TABLE_SIZE - 1) + 0.5f), SPECULAR_TABLE_SIZE - 1);
        dest[0] = ambient + diffuse * (w * c + 1f - w);
        dest[1] = w * specular * specularTable[entry];
    }
}
