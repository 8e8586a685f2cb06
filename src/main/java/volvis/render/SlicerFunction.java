package volvis.render;

import volvis.volume.Volume;

/**
 * One plane through the volume ({@link Slice}: across a grid axis, or facing the viewer, at a position
 * through the volume): one sample where the ray crosses it, through the colour map ({@link Frame#mapColour})
 * or the transfer function (its colour weighted by its opacity).
 */
final class SlicerFunction implements RayFunction {
    static final ModeDefinition DEFINITION = new ModeDefinition("slicer", "Slicer", ModeDefinition.Colouring.COLOUR_MAP,
            ModeDefinition.Lighting.NONE, ModeDefinition.Skipping.NONE, ModeDefinition.Samples.ON_THE_SLICE, SlicerFunction::new);

    private final Frame f;
    private final Volume volume;
    private final double[] eye;
    /** The plane's unit normal n and n · (p0 − eye), p0 a point of the plane, in the grid's frame. */
    private final double[] normal;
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
        double[] c = volume.localCentre();
        Slice slice = f.settings.slice();
        double[] p0 = c.clone();
        int a = slice.axis().index();
        if (a < 0) {
            // facing the viewer, from the near side of the box (0) to the far one (1)
            this.normal = f.camera.forward();
            double[] e = volume.extent();
            double depth = Math.abs(normal[0]) * e[0] + Math.abs(normal[1]) * e[1] + Math.abs(normal[2]) * e[2];
            for (int k = 0; k < 3; k++) {
                p0[k] = c[k] + (slice.position() - 0.5) * depth * normal[k];
            }
        } else {
            this.normal = new double[3];
            normal[a] = 1;
            int n = volume.dims()[a];
            // a plane on a face is kept just inside, where the rays are clipped (RaycastRenderer.INSET)
            double idx = n > 1 ? Math.max(RaycastRenderer.INSET, Math.min(n - 1 - RaycastRenderer.INSET, slice.voxel(n))) : 0;
            p0[a] = volume.origin()[a] + idx * volume.spacing()[a];
        }
        this.planeDistance = Camera.dot(Camera.sub(p0, eye), normal);
        this.origin = volume.origin();
        this.spacing = volume.spacing();
        this.xMax = volume.nx() - 1;
        this.yMax = volume.ny() - 1;
        this.zMax = volume.nz() - 1;
    }

    @Override
    public int trace(Ray ray) {
        double cos = ray.dirX * normal[0] + ray.dirY * normal[1] + ray.dirZ * normal[2];
        if (cos == 0) {
            return Pixels.argb(0, 0, 0);
        }
        double t = planeDistance / cos;
        if (!(t >= 0)) {
            return Pixels.argb(0, 0, 0);
        }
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
        float v = f.sample(x, y, z);
        if (f.colourMap == ColourMap.TRANSFER_FUNCTION) {
            // the transfer function's colour weighted by its opacity: a slice of what compositing shows
            int i = f.lutIndex(v);
            float a = f.lutAlphaRaw[i];
            return Pixels.argb(a * f.lutR[i], a * f.lutG[i], a * f.lutB[i]);
        }
        return f.mapColour(v);
    }

    private static float clamp(float c, float max) {
        return c < 0f ? 0f : (c > max ? max : c);
    }
}
