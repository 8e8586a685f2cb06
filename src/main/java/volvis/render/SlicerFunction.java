package volvis.render;

import volvis.volume.Volume;

/**
 * The view-aligned plane through the volume's centre: one sample where the ray crosses it, grey over
 * the volume's range or through the transfer function (its colour weighted by its opacity).
 */
final class SlicerFunction implements RayFunction {
    private final Frame f;
    private final Volume volume;
    private final double[] eye;
    private final double[] forward;
    private final double planeDistance;
    private final double[] origin;
    private final double[] spacing;
    private final float lo;
    private final float inv;

    SlicerFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.eye = f.camera.eye();
        this.forward = f.camera.forward();
        double[] c = volume.localCentre();
        this.planeDistance = Camera.dot(Camera.sub(c, eye), forward);
        this.origin = volume.origin();
        this.spacing = volume.spacing();
        this.lo = volume.min();
        this.inv = volume.max() > volume.min() ? 1f / (volume.max() - volume.min()) : 0f;
    }

    @Override
    public int trace(Ray ray) {
        double cos = ray.dirX * forward[0] + ray.dirY * forward[1] + ray.dirZ * forward[2];
        if (cos <= 0) {
            return Pixels.argb(0, 0, 0);
        }
        double t = planeDistance / cos;
        if (t < ray.tEnter || t > ray.tExit) {
            return Pixels.argb(0, 0, 0);
        }
        float x = (float) ((eye[0] + t * ray.dirX - origin[0]) / spacing[0]);
        float y = (float) ((eye[1] + t * ray.dirY - origin[1]) / spacing[1]);
        float z = (float) ((eye[2] + t * ray.dirZ - origin[2]) / spacing[2]);
        float v = f.trilinear ? volume.sampleTrilinearVoxel(x, y, z) : volume.sampleNearestVoxel(x, y, z);
        if (f.settings.colourSlicerAndMip()) {
            int i = f.lutIndex(v);
            float a = f.lutAlphaRaw[i];
            return Pixels.argb(a * f.lutR[i], a * f.lutG[i], a * f.lutB[i]);
        }
        float grey = (v - lo) * inv;
        return Pixels.argb(grey, grey, grey);
    }
}
