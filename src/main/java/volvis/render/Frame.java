package volvis.render;

import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * The per-frame state shared by all threads of one render: the scene reduced to arrays (lookup
 * tables with opacity already corrected for the step, packed 2D widgets), the camera and settings.
 * Immutable once built.
 */
public final class Frame {
    static final int SPECULAR_TABLE_SIZE = 1024;

    final Volume volume;
    final GradientVolume gradient;
    final Camera camera;
    final RenderSettings settings;
    final int width;
    final int height;
    final double step;
    final boolean trilinear;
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
    final float[] specularTable;
    /** Gradient magnitudes below this are too weak to give a normal: such samples are left unshaded. */
    final float minGradient;
    final float earlyTermination;
    /**
     * a' = 1 − (1 − a)^step (opacity per world unit) at a = i / {@link #OPACITY_TABLE_STEPS}, for i = 0 .. steps (one entry
     * more, so that linear interpolation between entries needs no end test): the 2D mode's opacity
     * correction without a power per sample.
     */
    final float[] opacityTable;
    static final int OPACITY_TABLE_STEPS = 4096;
    /** Whether ray functions may pass over blocks that cannot change the pixel. */
    final boolean skipping;
    /**
     * Blocks the 1D transfer function leaves transparent (compositing with skipping on), else null.
     * Held with its key, so the next frame can reuse it.
     */
    final EmptyBlocks emptyBlocks;

    /** A frame that skips no blocks. */
    Frame(Scene scene, Camera camera, RenderSettings settings, int width, int height) {
        this(scene, camera, settings, width, height, false, null);
    }

    /**
     * A frame that, with {@code skipping}, passes over blocks that cannot contribute; {@code previous}
     * (may be null) is the last frame's {@link EmptyBlocks}, reused if it still applies.
     */
    Frame(Scene scene, Camera camera, RenderSettings settings, int width, int height, boolean skipping,
          EmptyBlocks previous) {
        this.volume = scene.volume();
        this.gradient = scene.gradient();
        // rays march in the grid's own frame, where it is axis aligned (a rigid motion: lengths and shading unchanged)
        this.camera = camera.inFrameOf(volume.grid());
        this.settings = settings;
        this.width = width;
        this.height = height;
        double[] s = volume.spacing();
        double base = settings.step() > 0 ? settings.step() : 0.5 * Math.min(s[0], Math.min(s[1], s[2]));
        this.step = settings.interactive() ? base * settings.interactiveStepFactor() : base;
        this.trilinear = settings.interpolation() == Interpolation.TRILINEAR;
        this.shading = settings.shading();
        TransferFunction.Table t = scene.transferFunction().table();
        this.table = t;
        this.lutR = t.r;
        this.lutG = t.g;
        this.lutB = t.b;
        this.lutAlphaRaw = t.a;
        // opacities are per unit distance (DESIGN.md); the scene says how long a unit is
        double steps = step / scene.opacityUnit();
        this.lutAlpha = t.opacityForStep(steps);
        this.widgets = scene.transferFunction2D().pack();
        Phong p = settings.phong();
        this.ambient = (float) p.ambient();
        this.diffuse = (float) p.diffuse();
        this.specular = (float) p.specular();
        this.specularTable = p.specularTable(SPECULAR_TABLE_SIZE);
        this.minGradient = gradient != null ? 1e-3f * gradient.maxMagnitude() : 0f;
        this.earlyTermination = (float) settings.earlyTermination();
        this.opacityTable = new float[OPACITY_TABLE_STEPS + 2];
        for (int i = 0; i < opacityTable.length; i++) {
            opacityTable[i] = (float) (1 - Math.pow(Math.max(0, 1 - i / (double) OPACITY_TABLE_STEPS), steps));
        }
        this.skipping = skipping;
        if (skipping && settings.mode() == RenderMode.COMPOSITE) {
            var bounds = volume.blockBounds();
            this.emptyBlocks = previous != null && previous.isFor(bounds, lutAlpha)
                    ? previous : EmptyBlocks.of(bounds, t, lutAlpha);
        } else if (skipping && settings.mode() == RenderMode.TF2D && gradient != null) {
            var bounds = volume.blockBounds();
            float[] g = gradient.blockMaxMagnitude();
            this.emptyBlocks = previous != null && previous.isFor2D(bounds, g, widgets)
                    ? previous : EmptyBlocks.of2D(bounds, g, widgets);
        } else {
            this.emptyBlocks = null;
        }
        if (settings.needsGradient() && gradient == null) {
            throw new IllegalArgumentException("this frame needs the gradient volume, and the scene has none");
        }
    }

    /** The step-corrected opacity for a 2D-classified opacity {@code a} in [0, 1], interpolated in {@link #opacityTable}. */
    float correctOpacity(float a) {
        float x = a * OPACITY_TABLE_STEPS;
        int i = (int) x;
        float lo = opacityTable[i];
        return lo + (x - i) * (opacityTable[i + 1] - lo);
    }

    /** Index into the 1D lookup table for value {@code v}. */
    int lutIndex(float v) {
        return table.index(v);
    }

    /**
     * Shades colour channel weights for a sample with gradient (gx, gy, gz) seen along unit world
     * direction (dirX, dirY, dirZ): writes {diffuse factor, specular term} into {@code dest}, or
     * {1, 0} where the gradient is too weak for a normal.
     */
    void lighting(float gx, float gy, float gz, float dirX, float dirY, float dirZ, float[] dest) {
        float m2 = gx * gx + gy * gy + gz * gz;
        // a weak gradient gives no normal: leave the sample unshaded. In uniform regions this is the
        // common case and the test is cheap; elsewhere the JIT has seen it by the end of a first frame
        if (m2 <= minGradient * minGradient) {
            dest[0] = 1f;
            dest[1] = 0f;
            return;
        }
        float nDotL = Math.abs(gx * dirX + gy * dirY + gz * dirZ) / (float) Math.sqrt(m2);
        // V·R ≤ 0 reads table entry 0, which is 0: an integer clamp, not a branch that grazing normals
        // would take only in some views (and make the JIT recompile the ray loop late)
        float vr = 2 * nDotL * nDotL - 1;
        int entry = Math.max(0, Math.min((int) (vr * (SPECULAR_TABLE_SIZE - 1) + 0.5f), SPECULAR_TABLE_SIZE - 1));
        dest[0] = ambient + diffuse * nDotL;
        dest[1] = specular * specularTable[entry];
    }
}
