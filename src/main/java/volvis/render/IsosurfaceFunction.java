package volvis.render;

import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * Isosurfaces: every crossing of any of the frame's isovalues along the ray, composited front to back in
 * its surface's colour and opacity (C += (1 − A) α_j c_j, A += (1 − A) α_j, so nested semi-transparent
 * surfaces show through one another), each lit by {@link Frame#lighting} with the gradient at the hit.
 *
 * <p>A crossing of isovalue c lies between consecutive samples v0, v1 with (v0 &lt; c) ≠ (v1 &lt; c).
 * It is refined by bisection of that step on the reconstructed field until the bracket holds no float
 * between its ends (23 halvings, see {@link #refine}): bisection because along a ray the trilinear field is only piecewise
 * cubic (its pieces change at every cell face) and the bracket must never be lost, as a secant may lose it
 * on such a curve; to float precision, because then the hit is the crossing itself, not one of many points
 * near it. Several crossings between the same two samples are composited
 * in the order of their refined positions, surfaces given one value (met at one point) in the order given.
 * NaN samples break the ray: no crossing is sought across one.
 *
 * <p>Where the ray enters through a cut ({@link Ray#cut}: a crop face or the clipping plane) already
 * inside a surface, its value at the cut (not at a jittered first sample past it) at or above its isovalue
 * (inside is the side of the larger values, the material of a CT or MRI threshold), the cut face is drawn in the colour and opacity of the
 * innermost such surface, lit with the cut's normal: the cut opens the solid, and the gradient says
 * nothing of its face. A volume one voxel thick is treated the same way, as a solid cut on both sides
 * along its flat axis: no ray crosses an isovalue between two samples there, and the sheet's part at or
 * above an isovalue is drawn as a face.
 *
 * <p>With skipping on, runs of samples in blocks that no isovalue passes through
 * ({@link EmptyBlocks#ofIsovalues}) are passed over except for their first and last samples, which
 * the crossings into and out of the run need: inside such a run no two consecutive samples bracket
 * an isovalue, so the image is the same.
 */
final class IsosurfaceFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("iso", "Isosurface", ModeDefinition.Colouring.ISOSURFACES,
            ModeDefinition.Lighting.ALWAYS, ModeDefinition.Skipping.TRANSPARENT_BLOCKS, ModeDefinition.Samples.ALONG_THE_RAY,
            IsosurfaceFunction::new);


    private final Frame f;
    private final Volume volume;
    private final GradientVolume gradient;
    private final BlockWalker walker;
    private final float[] grad = new float[3];
    private final float[] cubicWork = new float[volvis.volume.TricubicVolume.WORK_LENGTH];
    private final float[] light = new float[2];
    /** The crossings found between two samples: position in steps past the first, and isovalue index. */
    private final float[] hitT;
    /** The flat axis of a volume one voxel thick (0, 1, 2), or −1. */
    private final int flatAxis;
    private final int[] hitJ;
    private Ray ray;
    private float r;
    private float g;
    private float b;
    private float a;

    IsosurfaceFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.gradient = f.gradient;
        this.walker = BlockWalker.overEmptyBlocks(f.volume, f.emptyBlocks);
        this.hitT = new float[f.isoValues.length];
        this.hitJ = new int[f.isoValues.length];
        this.flatAxis = volume.nx() == 1 ? 0 : volume.ny() == 1 ? 1 : volume.nz() == 1 ? 2 : -1;
    }

    @Override
    public int trace(Ray rr) {
        ray = rr;
        r = 0;
        g = 0;
        b = 0;
        a = 0;
        final float stop = f.earlyTermination;
        final BlockWalker w = walker;
        w.start(rr);
        if (rr.samples > 0 && (rr.cut || flatAxis >= 0)) {
            float nx = rr.cut ? rr.cutNx : flatAxis == 0 ? 1f : 0f;
            float ny = rr.cut ? rr.cutNy : flatAxis == 1 ? 1f : 0f;
            float nz = rr.cut ? rr.cutNz : flatAxis == 2 ? 1f : 0f;
            // inside or not at the cut itself: with jitter the first sample lies up to a step past it, and a surface in
            // that gap is the gap's crossing below, not a face too (nor is a face lost where the gap leaves the solid)
            face(rr.entry < 0 ? f.sampleEntry(rr) : sample(0), nx, ny, nz);
        }
        if (rr.samples > 0 && rr.entry < 0) {
            // the jitter's gap between the entry and the first sample: a surface there would be missed
            float v0 = f.sampleEntry(rr);
            float v1 = sample(0);
            if (!Float.isNaN(v0) && !Float.isNaN(v1)) {
                crossings(v0, v1, rr.entry, -rr.entry);
            }
        }
        float prev = Float.NaN;
        int end;
        while ((end = w.nextRun()) >= 0) {
            if (w.empty) {
                // no crossing inside the run: only its ends can bracket one with their neighbours
                int s = w.first;
                float v = sample(s);
                if (!Float.isNaN(prev)) {
                    crossings(prev, v, s - 1, 1f);
                }
                // its last sample (the first again for a run of one)
                prev = sample(end);
            } else {
                for (int s = w.first; s <= end; s++) {
                    float v = sample(s);
                    if (!Float.isNaN(prev) && !Float.isNaN(v)) {
                        crossings(prev, v, s - 1, 1f);
                        if (a >= stop) {
                            break;
                        }
                    }
                    prev = v;
                }
            }
            if (a >= stop) {
                break;
            }
        }
        int last = rr.samples - 1;
        if (last >= 0 && a < stop && rr.exit > last) {
            // the piece after the last sample, up to a step before the exit: a surface against the far face is there
            float v0 = sample(last);
            float v1 = f.sampleExit(rr);
            if (!Float.isNaN(v0) && !Float.isNaN(v1)) {
                crossings(v0, v1, last, rr.exit - last);
            }
        }
        ray = null;
        return Pixels.argb(r, g, b);
    }

    private float sample(float s) {
        return f.sampleAt(ray, s);
    }

    /**
     * Composites the crossings between the points s0 (value v0) and s0 + span (value v1) of the ray, in sample
     * numbers (span 1 between two samples, less for the pieces at the entry and the exit), nearest first.
     */
    private void crossings(float v0, float v1, float s0, float span) {
        final float[] iso = f.isoValues;
        int n = 0;
        for (int j = 0; j < iso.length; j++) {
            float c = iso[j];
            if ((v0 < c) != (v1 < c)) {
                float t = refine(c, v0 < c, s0, span);
                // insertion by position, for front-to-back order
                int k = n++;
                while (k > 0 && hitT[k - 1] > t) {
                    hitT[k] = hitT[k - 1];
                    hitJ[k] = hitJ[k - 1];
                    k--;
                }
                hitT[k] = t;
                hitJ[k] = j;
            }
        }
        for (int k = 0; k < n && a < f.earlyTermination; k++) {
            shade(s0 + hitT[k] * span, hitJ[k]);
        }
    }

    /**
     * Where in [0, 1) of the span past point s0 (in sample numbers) the field crosses c, given that it lies on the
     * side {@code below0} says at 0 and on the other at 1. The bracket is kept as 1 + t, in [1, 2), where floats lie evenly 2^-23
     * apart, and halved until no float lies strictly inside it (23 halvings): its near end is the crossing, to
     * that precision, whatever the field does between.
     */
    private float refine(float c, boolean below0, float s0, float span) {
        float lo = 1f;
        float hi = 2f;
        while (true) {
            float mid = 0.5f * (lo + hi);
            if (!(mid > lo && mid < hi)) {
                return lo - 1f;
            }
            if ((sample(s0 + (mid - 1f) * span) < c) == below0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }

    /** Composites surface j lit at s steps along the ray. */
    private void shade(float s, int j) {
        Ray q = ray;
        float x = q.x0 + s * q.dx;
        float y = q.y0 + s * q.dy;
        float z = q.z0 + s * q.dz;
        if (f.cubic != null) {
            // the reconstructed surface's own normal
            f.cubic.sampleWithGradient(x, y, z, grad, cubicWork);
        } else if (f.trilinear) {
            gradient.sampleTrilinearVoxel(x, y, z, grad);
        } else {
            gradient.sampleNearestVoxel(x, y, z, grad);
        }
        f.lighting(grad[0], grad[1], grad[2], (float) q.dirX, (float) q.dirY, (float) q.dirZ, light);
        composite(j);
    }

    /** Composites the cut face at a first sample of value v, if v is inside a surface: the innermost one's colour, lit with normal n. */
    private void face(float v, float nx, float ny, float nz) {
        final float[] iso = f.isoValues;
        int j = iso.length - 1;
        // ascending isovalues: the last at or below v is the innermost surface v is inside of
        while (j >= 0 && !(iso[j] <= v)) {
            j--;
        }
        if (j >= 0) {
            f.lightingUnit(nx, ny, nz, (float) ray.dirX, (float) ray.dirY, (float) ray.dirZ, light);
            composite(j);
        }
    }

    /** Adds surface j, lit by {@link #light}, behind what is composited so far. */
    private void composite(int j) {
        float weight = (1f - a) * f.isoAlpha[j];
        r += weight * (f.isoR[j] * light[0] + light[1]);
        g += weight * (f.isoG[j] * light[0] + light[1]);
        b += weight * (f.isoB[j] * light[0] + light[1]);
        a += weight;
    }
}
