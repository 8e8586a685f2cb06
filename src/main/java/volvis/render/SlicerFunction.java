package volvis.render;

import volvis.volume.Volume;

/**
 * The view-aligned plane through the volume's centre: one sample where the ray crosses it, grey over
 * the volume's range ({@link Frame#greyLo}) or through the transfer function (its colour weighted by its
 * opacity).
 */
final class SlicerFunction implements RayFunction {
    private final Frame f;
    private final Volume volume;
    private final double[] eye;
    private final double[] forward;
    private final double planeDistance;
    private final double[] origin;
    private final double[] spacing;
    private final float xMax;
    private final float yMax;
    private final float zMax;

    SlicerFunction(Frame f) {
        this.f = f;
        this.volume = f.volume;
        this.eye = f.camera.eye();
        this.forward = f.camera.forward();
        double[] c = volume.localCentre();
        this.planeDistance = Camera.dot(Camera.sub(c, eye), forward);
        this.origin = volume.origin();
        this.spacing = volume.spacing();
        this.xMax = volume.nx() - 1;
        this.yMax = volume.ny() - 1;
        this.zMax = volume.nz() - 1;
    }

    @Override
    public int trace(Ray ray) {
        double cos = ray.dirX * forward[0] + ray.dirY * forward[1] + ray.dirZ * forward[2];
        if (cos <= 0) {
            return Pixels.argb(0, 0, 0);
        }
        double t = planeDistance / cos;
        // a relative tolerance for rounding: on a volume one voxel thick, seen face on, the plane and the
        // volume coincide, and t, tEnter and tExit are one number computed three ways
        double tolerance = 1e-9 * (ray.tExit + 1);
        if (t < ray.tEnter - tolerance || t > ray.tExit + tolerance) {
            return Pixels.argb(0, 0, 0);
        }
        // clamped into the volume, for the same reason (the point is inside up to rounding)
        float x = clamp((float) ((eye[0] + t * ray.dirX - origin[0]) / spacing[0]), xMax);
        float y = clamp((float) ((eye[1] + t * ray.dirY - origin[1]) / spacing[1]), yMax);
        float z = clamp((float) ((eye[2] + t * ray.dirZ - origin[2]) / spacing[2]), zMax);
        float v = f.trilinear ? volume.sampleTrilinearVoxel(x, y, z) : volume.sampleNearestVoxel(x, y, z);
        if (f.settings.colourSlicerAndMip()) {
            int i = f.lutIndex(v);
            float a = f.lutAlphaRaw[i];
            return Pixels.argb(a * f.lutR[i], a * f.lutG[i], a * f.lutB[i]);
        }
        float grey = (v - f.greyLo) * f.greyScale;
        return Pixels.argb(grey, grey, grey);
    }

    private static float clamp(float c, float max) {
        return c < 0f ? 0f : (c > max ? max : c);
    }
}
