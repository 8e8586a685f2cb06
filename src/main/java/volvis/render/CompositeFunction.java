package volvis.render;

import volvis.volume.Cell;
import volvis.volume.GradientVolume;
import volvis.volume.TricubicVolume;
import volvis.volume.Volume;

/**
 * Compositing through the 1D transfer function, front to back:
 * C += (1 − A) α_i c_i, A += (1 − A) α_i, which equals the back-to-front recursion
 * C_i = α_i c_i + (1 − α_i) C_{i−1}; stops once A reaches the early-termination threshold.
 * Opacity is corrected for the step; with shading, c_i is lit by {@link Phong}. With skipping on,
 * runs of samples in blocks that the transfer function leaves transparent ({@link EmptyBlocks}) are
 * passed over: their α_i are all 0, so the sums are unchanged. Where the ray enters through a cut
 * ({@link Ray#cut}) and its first sample is not transparent, that sample is lit with the cut's normal.
 */
final class CompositeFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("composite", "Compositing", ModeDefinition.Colouring.TRANSFER_FUNCTION_1D,
            ModeDefinition.Lighting.OPTIONAL, ModeDefinition.Skipping.TRANSPARENT_BLOCKS, ModeDefinition.Samples.ALONG_THE_RAY,
            CompositeFunction::new);

    private final Frame f;
    private final Volume volume;
    private final GradientVolume gradient;
    private final float[] cubicWork = new float[TricubicVolume.WORK_LENGTH];
    /** Hands out the runs outside transparent blocks (the whole ray when the frame does not skip). */
    private final BlockWalker walker;

    CompositeFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.gradient = f.gradient;
        this.walker = BlockWalker.overEmptyBlocks(f.volume, f.emptyBlocks);
    }

    @Override
    public int trace(Ray ray) {
        final Frame fr = f;
        final Volume vol = volume;
        final boolean trilinear = fr.trilinear;
        final TricubicVolume cubic = fr.cubic;
        final boolean shading = fr.shading;
        final float[] lr = fr.lutR;
        final float[] lg = fr.lutG;
        final float[] lb = fr.lutB;
        final float[] la = fr.lutAlpha;
        final float stop = fr.earlyTermination;
        final float dirX = (float) ray.dirX;
        final float dirY = (float) ray.dirY;
        final float dirZ = (float) ray.dirZ;
        float r = 0;
        float g = 0;
        float b = 0;
        float a = 0;
        final BlockWalker w = walker;
        // scratch as locals, not fields: escape analysis keeps them in registers, where fields would be
        // stored to memory at every sample (7 % of a shaded frame's time)
        final Cell c = new Cell();
        final float[] grad = new float[3];
        final float[] light = new float[2];
        w.start(ray);
        int end;
        march:
        while ((end = w.nextOccupied()) >= 0) {
            for (int s = w.first; s <= end; s++) {
                float x = ray.x0 + s * ray.dx;
                float y = ray.y0 + s * ray.dy;
                float z = ray.z0 + s * ray.dz;
                // trilinear: the cell is found once, for the value and (if shaded) the gradient
                boolean inside = false;
                float v;
                if (trilinear) {
                    inside = vol.locate(x, y, z, c);
                    v = inside ? vol.interpolate(c) : 0f;
                } else if (cubic != null) {
                    v = cubic.sample(x, y, z);
                } else {
                    v = vol.sampleNearestVoxel(x, y, z);
                }
                int i = fr.lutIndex(v);
                float alpha = la[i];
                if (alpha <= 0f) {
                    continue;
                }
                float cr = lr[i];
                float cg = lg[i];
                float cb = lb[i];
                // ray.cut before s == 0: a frame without a cut then never takes this branch, whichever samples show first,
                // so that the compiled loop is not thrown away when the view turns
                if (shading && ray.cut && s == 0) {
                    // the ray enters through a crop face or the clipping plane into material: the cut's face, not
                    // the gradient (which says nothing of it), gives the normal
                    fr.lightingUnit(ray.cutNx, ray.cutNy, ray.cutNz, dirX, dirY, dirZ, light);
                    cr = cr * light[0] + light[1];
                    cg = cg * light[0] + light[1];
                    cb = cb * light[0] + light[1];
                } else if (shading) {
                    if (inside) {
                        gradient.interpolate(c, grad);
                    } else if (cubic != null) {
                        // the cubic value was found without its gradient: most samples are transparent
                        cubic.sampleWithGradient(x, y, z, grad, cubicWork);
                    } else if (trilinear) {
                        // outside the volume by rounding (the cell was not found): 0, as the trilinear sampler gives it there
                        grad[0] = 0f;
                        grad[1] = 0f;
                        grad[2] = 0f;
                    } else {
                        gradient.sampleNearestVoxel(x, y, z, grad);
                    }
                    fr.lighting(grad[0], grad[1], grad[2], dirX, dirY, dirZ, light);
                    cr = cr * light[0] + light[1];
                    cg = cg * light[0] + light[1];
                    cb = cb * light[0] + light[1];
                }
                float weight = (1f - a) * alpha;
                r += weight * cr;
                g += weight * cg;
                b += weight * cb;
                a += weight;
                if (a >= stop) {
                    break march;
                }
            }
        }
        return Pixels.argb(r, g, b);
    }
}
