package volvis.render;

import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * A perspective pinhole camera. Pixel (x, y) of a W x H image looks through
 * ((2(x + 0.5)/W − 1) tan(fov_x / 2), (1 − 2(y + 0.5)/H) tan(fov_y / 2), −1) in camera space, which
 * {@link #rayDirection} turns into world space; y grows downwards in the image.
 *
 * <p>{@link #resetFor} places it as VTK's ResetCamera does (DESIGN.md), so that our frames and the VTK
 * anchor's cover the same pixels; {@link #fromGl} builds it from the window's OpenGL matrices, so
 * that the ray-cast image lines up with geometry drawn by OpenGL.
 */
public final class Camera {
    /** The vertical field of view of {@code render}, {@code bench} and the window, in degrees. */
    public static final double DEFAULT_FOV_Y = 30;

    private final double[] eye;
    private final double[] right;
    private final double[] up;
    private final double[] back;
    private final double tanHalfX;
    private final double tanHalfY;

    private Camera(double[] eye, double[] right, double[] up, double[] back, double tanHalfX, double tanHalfY) {
        this.eye = eye;
        this.right = right;
        this.up = up;
        this.back = back;
        this.tanHalfX = tanHalfX;
        this.tanHalfY = tanHalfY;
    }

    /**
     * A camera at {@code eye} looking at {@code centre}, with {@code upHint} projected to be
     * perpendicular to the view direction, vertical field of view {@code fovYDeg} and aspect ratio
     * width / height.
     */
    public static Camera lookAt(double[] eye, double[] centre, double[] upHint, double fovYDeg, double aspect) {
        double[] back = normalize(sub(eye, centre));
        double[] right = normalize(cross(upHint, back));
        double[] up = cross(back, right);
        double t = Math.tan(Math.toRadians(fovYDeg) / 2);
        return new Camera(eye.clone(), right, up, back, t * aspect, t);
    }

    /** The distance at which a sphere of {@code radius} just fits a vertical field of view {@code fovYDeg}. */
    public static double fitDistance(double radius, double fovYDeg) {
        return radius / Math.sin(Math.toRadians(fovYDeg) / 2);
    }

    /**
     * Radius of the volume's bounding sphere: half the diagonal of its world-axis-aligned bounding
     * box (VTK's bounds, so an oblique grid is framed as VTK frames it), in world units.
     */
    public static double boundingRadius(Volume v) {
        return 0.5 * v.grid().worldDiagonal();
    }

    /**
     * This camera seen from the frame of {@code grid} ({@link Grid#localFromWorld}): the same rays,
     * expressed where the grid is axis aligned. {@code this} for an axis-aligned grid.
     */
    public Camera inFrameOf(Grid grid) {
        if (grid.isAxisAligned()) {
            return this;
        }
        return new Camera(grid.localFromWorld(eye), grid.localFromWorldDirection(right), grid.localFromWorldDirection(up),
                grid.localFromWorldDirection(back), tanHalfX, tanHalfY);
    }

    /**
     * VTK's ResetCamera, then Azimuth(θ) and Elevation(φ): the eye at
     * centre + d (cos φ sin θ, sin φ, cos φ cos θ), d = radius / sin(15°), looking at the centre with +y up.
     */
    public static Camera resetFor(Volume v, double azimuthDeg, double elevationDeg, double aspect) {
        return resetFor(v, azimuthDeg, elevationDeg, aspect, HOME);
    }

    /** DESIGN.md's reset view, rows right, up, back in world coordinates: from +z with +y up. */
    private static final double[] HOME = {1, 0, 0, 0, 1, 0, 0, 0, 1};

    /**
     * The reset view's rotation (rows right, up, back in world coordinates) for a body whose world frame is {@code frame}:
     * seen from the front, superior up (a face, not a head from below). "RAS": anterior is +y, so the eye is on +y;
     * "LPS": anterior is −y. Other frames or null: DESIGN.md's camera, from +z with +y up. The window and the command
     * line start from it alike.
     */
    public static double[] home(String frame) {
        if ("RAS".equals(frame)) {
            return new double[] {-1, 0, 0, 0, 0, 1, 0, 1, 0};
        }
        if ("LPS".equals(frame)) {
            return new double[] {1, 0, 0, 0, 0, 1, 0, -1, 0};
        }
        return HOME.clone();
    }

    /**
     * {@link #home(String)} for {@code v}: a sheet, one voxel thick along one axis (a 2D image), is seen face on from the
     * side {@link #planeSide} gives, with the up of {@link #upFor}, where the frame's reset view would see it edge on or
     * at a slant; otherwise, and for a sheet the reset view already faces, the frame's reset view unchanged.
     */
    public static double[] home(String frame, Volume v) {
        double[] h = home(frame);
        double[] n = sheetNormal(v);
        if (n == null) {
            return h;
        }
        double[] side = planeSide(n, frame);
        if (dot(normalize(side), new double[] {h[6], h[7], h[8]}) > 0.999999) {
            return h;
        }
        return facingRotation(side, h);
    }

    /**
     * The rotation (rows right, up, back in world coordinates) of a view looking along {@code -back} (any length), with
     * the up of {@link #upFor} for the reset view {@code home}: how the window and a sheet's reset view face a plane.
     */
    public static double[] facingRotation(double[] back, double[] home) {
        double[] b = normalize(back);
        double[] up = upFor(b, new double[] {home[3], home[4], home[5]}, new double[] {home[6], home[7], home[8]});
        double[] right = cross(up, b);
        return new double[] {right[0], right[1], right[2], up[0], up[1], up[2], b[0], b[1], b[2]};
    }

    /** The world direction of the one axis along which {@code v} is a single voxel thick (a sheet), or null. */
    static double[] sheetNormal(Volume v) {
        int[] d = {v.nx(), v.ny(), v.nz()};
        int flat = -1;
        for (int a = 0; a < 3; a++) {
            if (d[a] == 1) {
                if (flat >= 0) {
                    return null;
                }
                flat = a;
            }
        }
        if (flat < 0) {
            return null;
        }
        double[] m = v.direction();
        return new double[] {m[flat], m[3 + flat], m[6 + flat]};
    }

    /**
     * The side a slice plane of normal {@code normal} (a world direction) is seen from: {@code normal} itself, the + side
     * of its grid axis, unless the body's world frame is "RAS" or "LPS"; then the side a radiologist sees that plane
     * from, whichever way the file stores its axes. A plane across left and right (sagittal) from the patient's left,
     * anterior on the image's left; across front and back (coronal) from the front, the patient's right on the image's
     * left; across head and feet (axial) from the feet, anterior up and the patient's right on the image's left (with the
     * up of {@link #upFor} for {@link #home}'s view). The plane's anatomical kind is the axis nearest its normal.
     */
    public static double[] planeSide(double[] normal, String frame) {
        if (!"RAS".equals(frame) && !"LPS".equals(frame)) {
            return normal.clone();
        }
        double[] h = home(frame);
        // home's rows: right is the patient's left (the front view), up superior, back anterior
        double left = normal[0] * h[0] + normal[1] * h[1] + normal[2] * h[2];
        double superior = normal[0] * h[3] + normal[1] * h[4] + normal[2] * h[5];
        double anterior = normal[0] * h[6] + normal[1] * h[7] + normal[2] * h[8];
        double towardsEye;
        if (Math.abs(left) >= Math.abs(superior) && Math.abs(left) >= Math.abs(anterior)) {
            towardsEye = left;
        } else if (Math.abs(anterior) >= Math.abs(superior)) {
            towardsEye = anterior;
        } else {
            towardsEye = -superior;
        }
        return towardsEye < 0 ? new double[] {-normal[0], -normal[1], -normal[2]} : normal.clone();
    }

    /**
     * {@link #resetFor(Volume, double, double, double)} about the reset view {@code home} (rows right R, up U, back B, as
     * {@link #home} gives them): the eye at centre + distance (cos φ sin θ R + sin φ U + cos φ cos θ B). With DESIGN.md's
     * home this is its camera, to the last bit (each product with 0 or 1 is exact).
     */
    public static Camera resetFor(Volume v, double azimuthDeg, double elevationDeg, double aspect, double[] home) {
        double[] c = v.centre();
        double d = fitDistance(boundingRadius(v), DEFAULT_FOV_Y);
        double th = Math.toRadians(azimuthDeg);
        double ph = Math.toRadians(elevationDeg);
        double[] off = inHome(home, d * Math.cos(ph) * Math.sin(th), d * Math.sin(ph), d * Math.cos(ph) * Math.cos(th));
        double[] eye = {c[0] + off[0], c[1] + off[1], c[2] + off[2]};
        // up is the direction the eye moves in as the elevation rises, (−sin φ sin θ, cos φ, −sin φ cos θ) in the home's
        // axes: it gives the right vector the home's up gives, at every elevation, and at the poles, where that up is the
        // view direction, the limit of the up vectors just short of them at this azimuth
        double[] upHint = inHome(home, -Math.sin(ph) * Math.sin(th), Math.cos(ph), -Math.sin(ph) * Math.cos(th));
        return lookAt(eye, c, upHint, DEFAULT_FOV_Y, aspect);
    }

    /** The world vector r R + u U + b B, R, U, B the rows of {@code home}. */
    public static double[] inHome(double[] home, double r, double u, double b) {
        return new double[] {
            r * home[0] + u * home[3] + b * home[6],
            r * home[1] + u * home[4] + b * home[7],
            r * home[2] + u * home[5] + b * home[8],
        };
    }

    /**
     * The up vector for a view along {@code -back} (the eye on the + side of {@code back}, a unit vector): {@code homeUp}
     * made orthogonal to it, unless it lies near {@code back} (|cos| above 0.9), then {@code homeBack} so. The rule the
     * window and the command line share for facing a slice plane: for DESIGN.md's camera (home up +y, home back +z) a
     * plane of the grid's y axis is seen from above with +z up.
     */
    public static double[] upFor(double[] back, double[] homeUp, double[] homeBack) {
        double[] hint = Math.abs(homeUp[0] * back[0] + homeUp[1] * back[1] + homeUp[2] * back[2]) > 0.9 ? homeBack : homeUp;
        double[] right = cross(hint, back);
        double n = Math.sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
        right = new double[] {right[0] / n, right[1] / n, right[2] / n};
        return cross(back, right);
    }

    /**
     * The reset view's distance and field of view, looking along {@code -back} at {@code v}'s centre with the up of
     * {@link #upFor} for DESIGN.md's camera (home up +y, home back +z): the command line's view of a slice plane.
     */
    public static Camera facing(Volume v, double[] back, double aspect) {
        return facing(v, back, aspect, HOME);
    }

    /** {@link #facing(Volume, double[], double)} with the up of {@link #upFor} for the reset view {@code home} ({@link #home}). */
    public static Camera facing(Volume v, double[] back, double aspect, double[] home) {
        double n = Math.sqrt(back[0] * back[0] + back[1] * back[1] + back[2] * back[2]);
        double[] b = {back[0] / n, back[1] / n, back[2] / n};
        double[] c = v.centre();
        double d = fitDistance(boundingRadius(v), DEFAULT_FOV_Y);
        double[] eye = {c[0] + d * b[0], c[1] + d * b[1], c[2] + d * b[2]};
        return lookAt(eye, c, upFor(b, new double[] {home[3], home[4], home[5]}, new double[] {home[6], home[7], home[8]}), DEFAULT_FOV_Y, aspect);
    }

    /**
     * The camera that sees what OpenGL shows with these column-major matrices: {@code modelview}
     * (camera from world, a rigid transform) and a perspective {@code projection} (as gluPerspective
     * or glFrustum with a centred frustum make).
     */
    public static Camera fromGl(double[] modelview, double[] projection) {
        // rows of the rotation part are the camera axes in world coordinates
        double[] right = {modelview[0], modelview[4], modelview[8]};
        double[] up = {modelview[1], modelview[5], modelview[9]};
        double[] back = {modelview[2], modelview[6], modelview[10]};
        double[] t = {modelview[12], modelview[13], modelview[14]};
        // eye = −Rᵀ t
        double[] eye = {
            -(right[0] * t[0] + up[0] * t[1] + back[0] * t[2]),
            -(right[1] * t[0] + up[1] * t[1] + back[1] * t[2]),
            -(right[2] * t[0] + up[2] * t[1] + back[2] * t[2]),
        };
        return new Camera(eye, right, up, back, 1 / projection[0], 1 / projection[5]);
    }

    /** Column-major OpenGL modelview matrix (camera from world). */
    public double[] glModelview() {
        double[] m = new double[16];
        for (int a = 0; a < 3; a++) {
            m[4 * a] = right[a];
            m[4 * a + 1] = up[a];
            m[4 * a + 2] = back[a];
        }
        m[12] = -dot(right, eye);
        m[13] = -dot(up, eye);
        m[14] = -dot(back, eye);
        m[15] = 1;
        return m;
    }

    /** Column-major OpenGL projection matrix with these clip planes. */
    public double[] glProjection(double near, double far) {
        double[] p = new double[16];
        p[0] = 1 / tanHalfX;
        p[5] = 1 / tanHalfY;
        p[10] = -(far + near) / (far - near);
        p[11] = -1;
        p[14] = -2 * far * near / (far - near);
        return p;
    }

    /**
     * The unit direction in world space of the ray through pixel (x, y) of a width x height image,
     * written into {@code dest}.
     */
    public void rayDirection(double x, double y, int width, int height, double[] dest) {
        double u = (2 * (x + 0.5) / width - 1) * tanHalfX;
        double v = (1 - 2 * (y + 0.5) / height) * tanHalfY;
        double dx = u * right[0] + v * up[0] - back[0];
        double dy = u * right[1] + v * up[1] - back[1];
        double dz = u * right[2] + v * up[2] - back[2];
        double inv = 1 / Math.sqrt(dx * dx + dy * dy + dz * dz);
        dest[0] = dx * inv;
        dest[1] = dy * inv;
        dest[2] = dz * inv;
    }

    /**
     * The image position (x, y), in pixels with (0, 0) the top-left corner of the top-left pixel, at
     * which world point {@code p} appears; {@code null} if it is behind the camera.
     */
    public double[] project(double[] p, int width, int height) {
        double[] d = sub(p, eye);
        double zc = -dot(d, back);
        if (zc <= 0) {
            return null;
        }
        double u = dot(d, right) / zc / tanHalfX;
        double v = dot(d, up) / zc / tanHalfY;
        return new double[] {(u + 1) * width / 2, (1 - v) * height / 2};
    }

    public double[] eye() {
        return eye.clone();
    }

    /** Unit view direction (from the eye into the scene). */
    public double[] forward() {
        return new double[] {-back[0], -back[1], -back[2]};
    }

    public double[] up() {
        return up.clone();
    }

    public double[] right() {
        return right.clone();
    }

    public double tanHalfFovX() {
        return tanHalfX;
    }

    public double tanHalfFovY() {
        return tanHalfY;
    }

    static double[] sub(double[] a, double[] b) {
        return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    }

    static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }

    static double[] normalize(double[] a) {
        double n = Math.sqrt(dot(a, a));
        return new double[] {a[0] / n, a[1] / n, a[2] / n};
    }
}
