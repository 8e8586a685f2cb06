package volvis.render;

import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * Compositing through Levoy's gradient-based 2D transfer function (Levoy 1988, eq. 3): each sample's
 * opacity comes from its value and its gradient magnitude; otherwise as {@link CompositeFunction}.
 */
final class TransferFunction2DFunction implements RayFunction {
    private final Frame f;
    private final Volume volume;
    private final GradientVolume gradient;
    private final TransferFunction2D.Packed widgets;
    private final float[] grad = new float[3];
    private final float[] light = new float[2];
    private final float[] rgba = new float[4];

    TransferFunction2DFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.gradient = f.gradient;
        this.widgets = f.widgets;
    }

    @Override
    public int trace(Ray ray) {
        final Frame fr = f;
        final Volume vol = volume;
        final boolean trilinear = fr.trilinear;
        final boolean shading = fr.shading;
        final float stop = fr.earlyTermination;
        final float exponent = fr.opacityExponent;
        final float dirX = (float) ray.dirX;
        final float dirY = (float) ray.dirY;
        final float dirZ = (float) ray.dirZ;
        float r = 0;
        float g = 0;
        float b = 0;
        float a = 0;
        for (int s = 0; s < ray.samples; s++) {
            float x = ray.x0 + s * ray.dx;
            float y = ray.y0 + s * ray.dy;
            float z = ray.z0 + s * ray.dz;
            float v;
            if (trilinear) {
                v = vol.sampleTrilinearVoxel(x, y, z);
                gradient.sampleTrilinearVoxel(x, y, z, grad);
            } else {
                v = vol.sampleNearestVoxel(x, y, z);
                gradient.sampleNearestVoxel(x, y, z, grad);
            }
            float gm = (float) Math.sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
            float alpha = widgets.classify(v, gm, rgba);
            if (alpha <= 0f) {
                continue;
            }
            alpha = alpha >= 1f ? 1f : (float) (1 - Math.pow(1 - alpha, exponent));
            float cr = rgba[0];
            float cg = rgba[1];
            float cb = rgba[2];
            if (shading) {
                fr.lighting(grad[0], grad[1], grad[2], dirX, dirY, dirZ, light);
                cr = cr * light[0] + light[1];
                cg = cg * light[0] + light[1];
                cb = cb * light[0] + light[1];
            }
            float w = (1f - a) * alpha;
            r += w * cr;
            g += w * cg;
            b += w * cb;
            a += w;
            if (a >= stop) {
                break;
            }
        }
        return Pixels.argb(r, g, b);
    }
}
