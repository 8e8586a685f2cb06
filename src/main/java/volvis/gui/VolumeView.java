package volvis.gui;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.awt.GLJPanel;
import java.awt.Dimension;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.nio.IntBuffer;
import volvis.render.Camera;
import volvis.render.RenderResult;
import volvis.volume.Volume;

/**
 * The 3D view: shows the latest ray-cast frame as a texture and draws the volume's bounding box over
 * it with OpenGL, using the matrices the frame was rendered with, so the two always line up. Left drag
 * turns the volume (a virtual trackball), the wheel zooms, right or middle drag pans.
 *
 * <p>Frames arrive from the render thread through {@link #takeFrame} and are drawn once {@link #draw} says so (the
 * status bar then describes them); drawing happens on the event thread and does no more than upload a texture.
 */
final class VolumeView extends GLJPanel implements GLEventListener {
    /** Hears that the camera moved; {@code interacting} is true while a drag is going on. */
    interface CameraListener {
        void cameraChanged(boolean interacting);
    }

    /**
     * A frame with the matrices it was rendered with, and the volume's box when it was asked for (null: the box shown
     * now), so that a new file's box is not drawn over the last file's image before the new one's first frame.
     */
    record ShownFrame(RenderResult result, double[] modelview, double[] projection, double[][] box) {
        ShownFrame(RenderResult result, double[] modelview, double[] projection) {
            this(result, modelview, projection, null);
        }
    }

    private volatile ViewCamera camera = new ViewCamera();
    private CameraListener listener = interacting -> { };
    /** The latest frame taken, which {@link #currentFrame} gives. */
    private volatile ShownFrame frame;
    /** The frame the view draws: the latest one {@link #draw} was given. */
    private volatile ShownFrame drawn;
    private ShownFrame uploaded;
    private volatile double[][] box;
    /** Counted by whichever thread shows a frame, so atomically. */
    private final java.util.concurrent.atomic.AtomicInteger framesShown = new java.util.concurrent.atomic.AtomicInteger();
    private volatile String label;
    /** The colour legend drawn in the lower right corner, or null. */
    private volatile volvis.io.ColourLegend legend;
    /** The slice's four corners in world coordinates, drawn as an outline; null for none. */
    private volatile double[][] sliceOutline;
    /** The crop box's eight corners in world space, ordered as {@link volvis.volume.Grid#worldCorners}, or null when nothing is cropped. */
    private volatile double[][] cropOutline;
    private int texture;

    VolumeView() {
        super(capabilities());
        // we draw upside down ourselves instead of GLJPanel flipping the whole picture in another pass:
        // on a software OpenGL that pass is a large share of the event thread's time per frame
        setSkipGLOrientationVerticalFlip(true);
        setPreferredSize(new Dimension(720, 640));
        setMinimumSize(new Dimension(200, 200));
        addGLEventListener(this);
        setFocusable(true);
        MouseAdapter mouse = new MouseAdapter() {
            private int lastX;
            private int lastY;
            private boolean dragging;

            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
                lastX = e.getX();
                lastY = e.getY();
                dragging = true;
                listener.cameraChanged(true);
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                if (!dragging) {
                    return;
                }
                int x = e.getX();
                int y = e.getY();
                if (javax.swing.SwingUtilities.isLeftMouseButton(e)) {
                    trackball(lastX, lastY, x, y);
                } else {
                    camera.pan(x - lastX, y - lastY, getWidth(), getHeight());
                }
                lastX = x;
                lastY = y;
                listener.cameraChanged(true);
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (dragging) {
                    dragging = false;
                    listener.cameraChanged(false);
                }
            }

            @Override
            public void mouseWheelMoved(MouseWheelEvent e) {
                camera.zoom(Math.pow(1.1, e.getPreciseWheelRotation()));
                listener.cameraChanged(false);
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
    }

    private static GLCapabilities capabilities() {
        GLCapabilities caps = new GLCapabilities(GLProfile.getMaxFixedFunc(true));
        caps.setDoubleBuffered(true);
        return caps;
    }

    /**
     * Outlines the slicer's plane of {@code v} (when {@code slice} is across an axis and the mode is
     * not the slicer, so that the user sees where the slice would cut), or nothing.
     */
    void showSlice(Volume v, volvis.render.Slice slice, boolean show) {
        int a = slice.axis().index();
        if (!show || a < 0) {
            sliceOutline = null;
        } else {
            int[] n = v.dims();
            double at = slice.voxel(n[a]);
            int u = (a + 1) % 3;
            int w = (a + 2) % 3;
            double[][] c = new double[4][];
            for (int k = 0; k < 4; k++) {
                double[] idx = new double[3];
                idx[a] = at;
                idx[u] = (k == 1 || k == 2) ? n[u] - 1 : 0;
                idx[w] = (k >= 2) ? n[w] - 1 : 0;
                c[k] = v.grid().worldFromVoxel(idx[0], idx[1], idx[2]);
            }
            sliceOutline = c;
        }
        repaint();
    }

    /** Outlines the crop box of {@code v} (null or {@link volvis.render.CropBox#FULL}: none). */
    void showCrop(Volume v, volvis.render.CropBox crop) {
        if (crop == null || crop.isFull()) {
            cropOutline = null;
        } else {
            int[] n = v.dims();
            double[][] c = new double[8][];
            for (int k = 0; k < 8; k++) {
                double[] idx = new double[3];
                for (int a = 0; a < 3; a++) {
                    idx[a] = ((k >> a) & 1) != 0 ? crop.hi(a) * (n[a] - 1) : crop.lo(a) * (n[a] - 1);
                }
                c[k] = v.grid().worldFromVoxel(idx[0], idx[1], idx[2]);
            }
            cropOutline = c;
        }
        repaint();
    }

    /** The crop box's corners drawn, or null. */
    double[][] cropOutline() {
        return cropOutline;
    }

    /** The slice outline drawn, or null. */
    double[][] sliceOutline() {
        return sliceOutline;
    }

    /** Text drawn in the top-left corner (file, field, step), or null for none. */
    void setLabel(String text) {
        label = text;
        repaint();
    }

    String label() {
        return label;
    }

    /** Draws {@code l} over the frame from now on (none for null). */
    void showLegend(volvis.io.ColourLegend l) {
        legend = l;
        repaint();
    }

    /** The colour legend drawn, or null. */
    volvis.io.ColourLegend legend() {
        return legend;
    }

    @Override
    protected void paintComponent(java.awt.Graphics g) {
        super.paintComponent(g);
        volvis.io.ColourLegend l = legend;
        if (l != null) {
            l.draw((java.awt.Graphics2D) g, 0, 0, getWidth(), getHeight());
        }
        String t = label;
        if (t != null && !t.isEmpty()) {
            java.awt.Graphics2D g2 = (java.awt.Graphics2D) g.create();
            g2.setRenderingHint(java.awt.RenderingHints.KEY_TEXT_ANTIALIASING, java.awt.RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            drawLabel(g2, t, 0, 0);
            g2.dispose();
        }
    }

    /** A pane's label as the view shows it and saved comparisons keep it: white on a dark box, at (x, y) + 4. */
    static void drawLabel(java.awt.Graphics2D g, String text, int x, int y) {
        java.awt.FontMetrics fm = g.getFontMetrics();
        g.setColor(new java.awt.Color(0, 0, 0, 150));
        g.fillRect(x + 4, y + 4, fm.stringWidth(text) + 10, fm.getHeight() + 4);
        g.setColor(java.awt.Color.WHITE);
        g.drawString(text, x + 9, y + 6 + fm.getAscent());
    }

    /** The camera this view turns; linked views' cameras share a pose ({@link ViewCamera#linkedTo}), each its own frame. */
    ViewCamera camera() {
        return camera;
    }

    /**
     * Makes this view turn {@code c}: to link it to another view, this view's camera {@link ViewCamera#linkedTo} the
     * other's (not the other's camera itself, whose frame is its own volume's); a {@link ViewCamera#copy} to unlink.
     */
    void useCamera(ViewCamera c) {
        camera = c;
    }

    void setCameraListener(CameraListener l) {
        listener = l;
    }

    /** Puts the camera back to the default view of {@code v} and forgets the old frame's box. */
    void resetCamera(Volume v) {
        resetCamera(v, null);
    }

    /** As {@link #resetCamera(Volume)}, the reset view facing a body in anatomical frame {@code frame} (RAS, LPS, or null). */
    void resetCamera(Volume v, String frame) {
        camera.resetFacing(v, frame);
        box = v.grid().worldCorners();
    }

    /** Draws the box of {@code v} from now on, keeping the camera (another field or step of the same grid). */
    void showBox(Volume v) {
        box = v.grid().worldCorners();
    }

    void resetView() {
        camera.reset();
        listener.cameraChanged(false);
    }

    /** Tells the camera's listener that the window turned the camera ({@link #turnToPlane}): a frame is asked for. */
    void cameraTurned() {
        listener.cameraChanged(false);
    }

    /**
     * Faces the slicer's plane {@code axis} (x, y or z of {@code v}'s grid) from the + side of that axis, or for a body in
     * RAS or LPS from the side a radiologist sees it ({@link Camera#planeSide}), without asking for a frame (a new dataset
     * asks for its own; the window calls {@link #cameraTurned}); whether it turned.
     */
    boolean turnToPlane(volvis.render.Slice.Axis axis, Volume v) {
        double[] normal = axis.worldDirection(v);
        if (normal == null) {
            return false;
        }
        camera.facePlane(normal);
        return true;
    }

    /**
     * After a linked view turned to face plane {@code axis} ({@link #turnToPlane}), this one faces the same plane of its own
     * volume {@code v} ({@link ViewCamera#facePlaneAlso}); no frame is asked for.
     */
    void turnToPlaneAlso(volvis.render.Slice.Axis axis, Volume v) {
        double[] normal = axis.worldDirection(v);
        if (normal != null) {
            camera.facePlaneAlso(normal);
        }
    }

    /** The camera for a frame of the current size, with its matrices. */
    ShownFrame cameraForFrame(int width, int height) {
        double aspect = width / (double) height;
        return new ShownFrame(null, camera.modelview(aspect), camera.projection(aspect), box);
    }

    static Camera cameraOf(ShownFrame f) {
        return Camera.fromGl(f.modelview(), f.projection());
    }

    /** Size in pixels that a frame should have to fill the view. */
    Dimension frameSize() {
        int w = Math.max(1, getSurfaceWidth() > 0 ? getSurfaceWidth() : getWidth());
        int h = Math.max(1, getSurfaceHeight() > 0 ? getSurfaceHeight() : getHeight());
        return new Dimension(w, h);
    }

    /**
     * Takes {@code r}, rendered for the frame {@code asked} ({@link #cameraForFrame}: its matrices and box), as the current
     * one ({@link #currentFrame}) without drawing it: the caller {@link #draw}s it once the status bar describes it, so
     * that no repaint meanwhile shows it under the last frame's stage. Any thread.
     */
    ShownFrame takeFrame(RenderResult r, ShownFrame asked) {
        ShownFrame f = new ShownFrame(r, asked.modelview(), asked.projection(), asked.box());
        frame = f;
        framesShown.incrementAndGet();
        return f;
    }

    /** Draws {@code f} from now on (a frame {@link #takeFrame} took). */
    void draw(ShownFrame f) {
        drawn = f;
        repaint();
    }

    /** The box drawn over {@code f}: the one of the volume it was asked for, else the one shown now. */
    double[][] boxOf(ShownFrame f) {
        return f.box() != null ? f.box() : box;
    }

    /** The frame drawn now, or null. */
    ShownFrame drawnFrame() {
        return drawn;
    }

    ShownFrame currentFrame() {
        return frame;
    }

    int framesShown() {
        return framesShown.get();
    }

    private void trackball(int x0, int y0, int x1, int y1) {
        double[] a = sphere(x0, y0);
        double[] b = sphere(x1, y1);
        double[] axis = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
        double dot = Math.max(-1, Math.min(1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]));
        camera.rotate(axis, 2 * Math.acos(dot));
    }

    /** Shoemake's virtual sphere: a point of the view mapped onto the unit sphere in camera space. */
    private double[] sphere(int x, int y) {
        double r = Math.min(getWidth(), getHeight()) / 2.0;
        double px = (x - getWidth() / 2.0) / r;
        double py = (getHeight() / 2.0 - y) / r;
        double d2 = px * px + py * py;
        if (d2 <= 1) {
            return new double[] {px, py, Math.sqrt(1 - d2)};
        }
        double n = Math.sqrt(d2);
        return new double[] {px / n, py / n, 0};
    }

    /** The size of the texture's storage (-1 before the first frame); used on the GL thread only. */
    private int textureWidth = -1;
    private int textureHeight = -1;
    /** How many times the texture's storage was (re)allocated: once per frame size, not once per frame. */
    private final java.util.concurrent.atomic.AtomicInteger textureAllocations = new java.util.concurrent.atomic.AtomicInteger();

    /** How many frames were uploaded into the texture. */
    private final java.util.concurrent.atomic.AtomicInteger textureUploads = new java.util.concurrent.atomic.AtomicInteger();

    int textureUploads() {
        return textureUploads.get();
    }

    /** Told of each frame as the view first draws it, on the event thread (tests: what the status bar said then). */
    private volatile java.util.function.Consumer<ShownFrame> drawnListener = f -> { };

    void setDrawnListener(java.util.function.Consumer<ShownFrame> l) {
        drawnListener = l;
    }

    @SuppressWarnings("ReferenceEquality") // the same frame object, not an equal one
    private boolean isUploaded(ShownFrame f) {
        return f == uploaded;
    }

    int textureAllocations() {
        return textureAllocations.get();
    }

    @Override
    public void init(GLAutoDrawable drawable) {
        GL2 gl = drawable.getGL().getGL2();
        gl.glClearColor(0, 0, 0, 1);
        int[] t = new int[1];
        gl.glGenTextures(1, t, 0);
        texture = t[0];
        uploaded = null;
        // a new context has a new, empty texture
        textureWidth = -1;
        textureHeight = -1;
    }

    @Override
    public void dispose(GLAutoDrawable drawable) {
        drawable.getGL().glDeleteTextures(1, new int[] {texture}, 0);
    }

    @Override
    public void reshape(GLAutoDrawable drawable, int x, int y, int width, int height) {
        listener.cameraChanged(false);
    }

    @Override
    public void display(GLAutoDrawable drawable) {
        GL2 gl = drawable.getGL().getGL2();
        gl.glViewport(0, 0, drawable.getSurfaceWidth(), drawable.getSurfaceHeight());
        gl.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT);
        ShownFrame f = drawn;
        if (f == null) {
            return;
        }
        RenderResult r = f.result();
        gl.glBindTexture(GL.GL_TEXTURE_2D, texture);
        // identity, not equality: each frame shown is a new object, uploaded once
        if (!isUploaded(f)) {
            drawnListener.accept(f);
            gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4);
            // ARGB ints are B, G, R, A bytes in little-endian memory: BGRA with 8_8_8_8_REV reads them on any host
            IntBuffer pixels = IntBuffer.wrap(r.argb());
            if (r.width() == textureWidth && r.height() == textureHeight) {
                // same size as the last frame: replace the pixels of the texture we have
                gl.glTexSubImage2D(GL.GL_TEXTURE_2D, 0, 0, 0, r.width(), r.height(), GL.GL_BGRA,
                        GL2.GL_UNSIGNED_INT_8_8_8_8_REV, pixels);
            } else {
                gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR);
                gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR);
                gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
                gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
                gl.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, r.width(), r.height(), 0, GL.GL_BGRA,
                        GL2.GL_UNSIGNED_INT_8_8_8_8_REV, pixels);
                textureWidth = r.width();
                textureHeight = r.height();
                textureAllocations.incrementAndGet();
            }
            uploaded = f;
            textureUploads.incrementAndGet();
        }
        gl.glMatrixMode(GL2.GL_PROJECTION);
        gl.glLoadIdentity();
        gl.glMatrixMode(GL2.GL_MODELVIEW);
        gl.glLoadIdentity();
        gl.glDisable(GL.GL_DEPTH_TEST);
        gl.glEnable(GL.GL_TEXTURE_2D);
        gl.glColor4f(1, 1, 1, 1);
        // image row 0 is the top of the picture. The panel shows its buffer without flipping it (we skip
        // its flip pass), so on a GL-oriented back end (an FBO, origin bottom left) buffer row 0, GL's
        // bottom, is shown at the top: image row 0 goes to y = -1 there, and the box is drawn upside down
        // too. A back end that is not GL oriented already has its origin at the top left.
        boolean upsideDown = isGLOriented();
        float top = upsideDown ? 1 : 0;
        float bottom = 1 - top;
        gl.glBegin(GL2.GL_QUADS);
        gl.glTexCoord2f(0, bottom);
        gl.glVertex2f(-1, -1);
        gl.glTexCoord2f(1, bottom);
        gl.glVertex2f(1, -1);
        gl.glTexCoord2f(1, top);
        gl.glVertex2f(1, 1);
        gl.glTexCoord2f(0, top);
        gl.glVertex2f(-1, 1);
        gl.glEnd();
        gl.glDisable(GL.GL_TEXTURE_2D);
        // the box of the volume the frame shows; the slice's outline only over a frame of the grid it lies in
        double[][] now = box;
        double[][] b = boxOf(f);
        boolean sameGrid = java.util.Arrays.deepEquals(b, now);
        if (b != null) {
            gl.glMatrixMode(GL2.GL_PROJECTION);
            gl.glLoadIdentity();
            if (upsideDown) {
                gl.glScaled(1, -1, 1);
            }
            gl.glMultMatrixd(f.projection(), 0);
            gl.glMatrixMode(GL2.GL_MODELVIEW);
            gl.glLoadMatrixd(f.modelview(), 0);
            gl.glEnable(GL.GL_BLEND);
            gl.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA);
            gl.glLineWidth(1.5f);
            gl.glColor4f(0.95f, 0.75f, 0.25f, 0.8f);
            edges(gl, b);
            double[][] crop = sameGrid ? cropOutline : null;
            if (crop != null) {
                gl.glColor4f(0.4f, 1.0f, 0.5f, 0.9f);
                edges(gl, crop);
            }
            double[][] sl = sameGrid ? sliceOutline : null;
            if (sl != null) {
                gl.glColor4f(0.35f, 0.8f, 1.0f, 0.9f);
                gl.glBegin(GL.GL_LINE_LOOP);
                for (double[] p : sl) {
                    gl.glVertex3d(p[0], p[1], p[2]);
                }
                gl.glEnd();
            }
            gl.glDisable(GL.GL_BLEND);
        }
    }

    /** The twelve edges of the box of corners {@code b}: they join corners that differ in one bit (one grid axis). */
    private static void edges(GL2 gl, double[][] b) {
        gl.glBegin(GL.GL_LINES);
        for (int c = 0; c < 8; c++) {
            for (int bit = 1; bit < 8; bit <<= 1) {
                if ((c & bit) == 0) {
                    double[] p = b[c];
                    double[] q = b[c | bit];
                    gl.glVertex3d(p[0], p[1], p[2]);
                    gl.glVertex3d(q[0], q[1], q[2]);
                }
            }
        }
        gl.glEnd();
    }
}
