package volvis.gui;

import volvis.render.Camera;
import volvis.volume.Volume;

/**
 * The window's camera: the volume turned by a rotation about its centre, seen from a distance along
 * +z of camera space, shifted by a pan. The OpenGL matrices are built here, and the ray caster's
 * {@link Camera} is made from those same matrices, so the image and the box drawn by OpenGL line up.
 * The reset view is DESIGN.md's camera (VTK's ResetCamera).
 */
final class ViewCamera {
    static final double NEAR_FRACTION = 0.01;
    /** The identity rotation, row-major: never written, only copied. */
    private static final double[] IDENTITY = {1, 0, 0, 0, 1, 0, 0, 0, 1};

    /**
     * What linked views share: the turn from each view's own reset view, and the zoom and pan as shares of each view's
     * own fit, so that views of volumes of any sizes and frames turn, zoom and pan together, each framing its own volume.
     */
    private static final class Pose {
        /**
         * The turn from each view's reset view, row-major: a view's rotation is this times its own {@link #home} (or its
         * own faced plane, {@link ViewCamera#faced}), so that linked views turn alike from their own reset views (a body in
         * RAS from the front, a simulation from +z).
         */
        final double[] turn = IDENTITY.clone();
        /** The eye's distance over the fitted distance. */
        double zoom = 1;
        /** The pan, in fitted distances. */
        double panX;
        double panY;
        /**
         * Counts the times the linked views were turned to face a plane or reset: a view's {@link #faced} start holds only
         * while this is the count it was set at.
         */
        int facings;

        Pose copy() {
            Pose p = new Pose();
            System.arraycopy(turn, 0, p.turn, 0, 9);
            p.zoom = zoom;
            p.panX = panX;
            p.panY = panY;
            p.facings = facings;
            return p;
        }
    }

    private final Pose pose;
    /** This view's own frame: the centre it turns about and the distance at which its volume fits. */
    private double[] centre = {0, 0, 0};
    private double fitDistance = 1;
    /**
     * The rotation this view's reset view starts from, rows right, up, back in world coordinates: the identity
     * (DESIGN.md's camera, from +z with +y up) unless {@link #resetFacing} said otherwise.
     */
    private double[] home = IDENTITY.clone();
    /** The body's world frame that {@link #resetFacing} was given ("RAS", "LPS", or null): the side planes are faced from. */
    private String frame;
    /**
     * The rotation facing this view's own plane, where the linked views last turned to face one ({@link #face},
     * {@link #faceAlso}): the turn applies to it instead of the home while {@link #facedAt} is the pose's count, so that linked
     * views of files in other frames each face their own plane and turn alike from there; null before any.
     */
    private double[] faced;
    private int facedAt = -1;

    /** Where this view's turn starts from: its faced plane while that holds, else its reset view. */
    private double[] start() {
        return faced != null && facedAt == pose.facings ? faced : home;
    }

    /** Camera from world rotation, row-major (row r is camera axis r in world coordinates): the turn times the start. */
    private double[] rotation() {
        return multiply(pose.turn, start());
    }

    private static double[] multiply(double[] a, double[] b) {
        double[] out = new double[9];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
            }
        }
        return out;
    }

    ViewCamera() {
        this(new Pose());
    }

    private ViewCamera(Pose pose) {
        this.pose = pose;
    }

    /** A camera in the same place, turned and moved on its own from now on. */
    ViewCamera copy() {
        return framedAsThis(pose.copy());
    }

    /**
     * A camera that turns, zooms and pans with {@code other} (the same pose, not a copy) about this one's own volume:
     * what a linked view of another file uses.
     */
    ViewCamera linkedTo(ViewCamera other) {
        ViewCamera c = framedAsThis(other.pose);
        if (other.pose != pose) {
            // a plane this view faced under its own pose's count means nothing under the other's; where the other faces a
            // plane, this one starts as turned from its own reset view as the other's start is from its (the same plane, for
            // a view of the same file; the window then turns views of other files to their own, MainWindow.alsoFacing)
            boolean holds = other.faced != null && other.facedAt == other.pose.facings;
            c.faced = holds ? multiply(multiply(other.faced, transpose(other.home)), home) : null;
            c.facedAt = holds ? other.pose.facings : -1;
        }
        return c;
    }

    private static double[] transpose(double[] a) {
        return new double[] {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]};
    }

    /** A camera of {@code p} with this one's frame: its centre, fitted distance, reset view and faced plane. */
    private ViewCamera framedAsThis(Pose p) {
        ViewCamera c = new ViewCamera(p);
        c.centre = centre.clone();
        c.fitDistance = fitDistance;
        c.home = home.clone();
        c.frame = frame;
        c.faced = faced;
        c.facedAt = facedAt;
        return c;
    }

    /** True if this camera and {@code other} turn together. */
    boolean linkedWith(ViewCamera other) {
        return pose == other.pose;
    }

    void reset(Volume v) {
        frame(v);
        reset();
    }

    /** Frames {@code v}: its centre to turn about and its fitted distance, the pose kept. */
    void frame(Volume v) {
        centre = v.centre();
        fitDistance = Camera.fitDistance(Camera.boundingRadius(v), Camera.DEFAULT_FOV_Y);
    }

    /**
     * Makes the reset view look at the front of a body whose world frame is {@code frame}: from
     * anterior, superior up (a face seen from the front, not a head from below). "RAS": anterior is
     * +y, so the eye is on +y; "LPS": anterior is −y. Other frames or null: DESIGN.md's camera.
     */
    void resetFacing(Volume v, String frame) {
        // a sheet (a 2D image) face on (Camera.home)
        home = Camera.home(frame, v);
        this.frame = frame;
        reset(v);
    }

    /**
     * Turns to face a slice plane of world normal {@code normal} ({@link #face}): from the + side of its grid axis, or for
     * a body in RAS or LPS from the side a radiologist sees it ({@link Camera#planeSide}).
     */
    void facePlane(double[] normal) {
        face(Camera.planeSide(normal, frame));
    }

    /**
     * After a linked view has faced a plane ({@link #facePlane}), faces this view's own plane of world normal
     * {@code normal} as that one did (the same pose, unturned): linked views of files in other frames each face their
     * own plane, and turn, zoom and pan together from there. Nothing happens to an unlinked view's pose.
     */
    void facePlaneAlso(double[] normal) {
        faceAlso(Camera.planeSide(normal, frame));
    }

    /**
     * Turns to look along {@code -back} (a world direction: the eye on its + side), at the fitted distance, unpanned: a
     * plane of normal {@code back} is then seen face on. Up is the reset view's up where it is not along {@code back}
     * (superior for a body in RAS or LPS, +y otherwise), else the reset view's back (anterior, or +z).
     */
    void face(double[] back) {
        // the linked views' faced planes so far no longer hold (a view not turned to its own as well, faceAlso, takes this
        // one's turn from its own reset view, as before planes were faced per view)
        pose.facings++;
        faceAlso(back);
        System.arraycopy(IDENTITY, 0, pose.turn, 0, 9);
        pose.zoom = 1;
        pose.panX = 0;
        pose.panY = 0;
    }

    /** This view's start facing {@code -back}, under the pose's current count: the turn then applies from there. */
    private void faceAlso(double[] back) {
        faced = Camera.facingRotation(back, home);
        facedAt = pose.facings;
    }

    void reset() {
        // every linked view back to its own reset view
        pose.facings++;
        System.arraycopy(IDENTITY, 0, pose.turn, 0, 9);
        pose.zoom = 1;
        pose.panX = 0;
        pose.panY = 0;
    }

    /** Turns the volume by {@code angle} radians about {@code axis}, given in camera coordinates. */
    void rotate(double[] axis, double angle) {
        double n = Math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        if (n == 0 || angle == 0) {
            return;
        }
        double x = axis[0] / n;
        double y = axis[1] / n;
        double z = axis[2] / n;
        double c = Math.cos(angle);
        double s = Math.sin(angle);
        double t = 1 - c;
        double[] r = {
            t * x * x + c, t * x * y - s * z, t * x * z + s * y,
            t * x * y + s * z, t * y * y + c, t * y * z - s * x,
            t * x * z - s * y, t * y * z + s * x, t * z * z + c,
        };
        // about a camera axis: the turn is taken first, then this (the view's rotation R·turn·home)
        double[] out = multiply(r, pose.turn);
        orthonormalize(out);
        System.arraycopy(out, 0, pose.turn, 0, 9);
    }

    /** Moves the eye closer (factor below 1) or farther, between a twentieth of the fitted distance and twenty times it. */
    void zoom(double factor) {
        pose.zoom = Math.max(0.05, Math.min(20, pose.zoom * factor));
    }

    /**
     * Shifts the view by (dx, dy) pixels of a viewport {@code width} x {@code height} pixels, so that what lies at
     * the centre's depth moves with the pointer: at the eye's distance for that viewport (see {@link #modelview(double)}).
     */
    void pan(double dx, double dy, int width, int height) {
        double d = viewDistance(width / (double) Math.max(1, height));
        double worldPerPixel = 2 * d * Math.tan(Math.toRadians(Camera.DEFAULT_FOV_Y / 2)) / Math.max(1, height);
        pose.panX -= dx * worldPerPixel / fitDistance;
        pose.panY += dy * worldPerPixel / fitDistance;
    }

    /** Column-major modelview: translate(−pan, −distance) · rotation · translate(−centre). */
    double[] modelview() {
        return modelview(1);
    }

    /**
     * The modelview for a viewport of this aspect ratio: in a view narrower than it is tall (a pane of a
     * comparison) the eye moves back so that the volume fits across as well as up and down.
     */
    double[] modelview(double aspect) {
        return modelviewAtDistance(viewDistance(aspect));
    }

    /** The eye's distance from the centre in a viewport of this aspect ratio: farther in one narrower than it is tall. */
    private double viewDistance(double aspect) {
        double distance = pose.zoom * fitDistance;
        if (aspect < 1 && aspect > 0) {
            double t = Math.tan(Math.toRadians(Camera.DEFAULT_FOV_Y / 2));
            double across = Math.atan(t * aspect);
            return distance * Math.sin(Math.toRadians(Camera.DEFAULT_FOV_Y / 2)) / Math.sin(across);
        }
        return distance;
    }

    private double[] modelviewAtDistance(double distance) {
        double[] rotation = rotation();
        double[] m = new double[16];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                m[4 * j + i] = rotation[3 * i + j];
            }
        }
        double[] rc = new double[3];
        for (int i = 0; i < 3; i++) {
            rc[i] = rotation[3 * i] * centre[0] + rotation[3 * i + 1] * centre[1] + rotation[3 * i + 2] * centre[2];
        }
        m[12] = -rc[0] - pose.panX * fitDistance;
        m[13] = -rc[1] - pose.panY * fitDistance;
        m[14] = -rc[2] - distance;
        m[15] = 1;
        return m;
    }

    /**
     * Column-major perspective projection for a viewport of this aspect ratio (width / height), its near and far
     * planes about the eye's distance in that viewport (farther back in a narrow pane: {@link #viewDistance}).
     */
    double[] projection(double aspect) {
        double f = 1 / Math.tan(Math.toRadians(Camera.DEFAULT_FOV_Y / 2));
        double distance = viewDistance(aspect);
        double near = Math.max(1e-3, distance * NEAR_FRACTION);
        double far = distance + 4 * fitDistance;
        double[] p = new double[16];
        p[0] = f / aspect;
        p[5] = f;
        p[10] = -(far + near) / (far - near);
        p[11] = -1;
        p[14] = -2 * far * near / (far - near);
        return p;
    }

    Camera camera(double aspect) {
        return Camera.fromGl(modelview(), projection(aspect));
    }

    private static void orthonormalize(double[] m) {
        // Gram-Schmidt on the rows, so rounding does not shear the view over many drags
        for (int r = 0; r < 3; r++) {
            for (int q = 0; q < r; q++) {
                double d = m[3 * r] * m[3 * q] + m[3 * r + 1] * m[3 * q + 1] + m[3 * r + 2] * m[3 * q + 2];
                for (int k = 0; k < 3; k++) {
                    m[3 * r + k] -= d * m[3 * q + k];
                }
            }
            double n = Math.sqrt(m[3 * r] * m[3 * r] + m[3 * r + 1] * m[3 * r + 1] + m[3 * r + 2] * m[3 * r + 2]);
            for (int k = 0; k < 3; k++) {
                m[3 * r + k] /= n;
            }
        }
    }
}
