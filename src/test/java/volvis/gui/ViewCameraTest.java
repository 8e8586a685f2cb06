package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import volvis.render.Camera;
import volvis.volume.DataType;
import volvis.volume.Volume;

class ViewCameraTest {
    private static final Volume V = new Volume("v", DataType.BYTE, new int[] {20, 30, 10}, new double[] {1, 0.5, 2},
            new double[] {5, 5, -3}, new float[20 * 30 * 10]);

    private static void assertSameRays(Camera a, Camera b, int w, int h) {
        double[] da = new double[3];
        double[] db = new double[3];
        assertArrayEquals(a.eye(), b.eye(), 1e-9);
        for (int y = 0; y < h; y += 13) {
            for (int x = 0; x < w; x += 11) {
                a.rayDirection(x, y, w, h, da);
                b.rayDirection(x, y, w, h, db);
                assertArrayEquals(da, db, 1e-9);
            }
        }
    }

    /** That the camera's rotation rows (right, up, back; from its column-major modelview) are {@code want}. */
    private static void assertAxes(double[][] want, ViewCamera c) {
        double[] m = c.modelview();
        double[][] got = {{m[0], m[4], m[8]}, {m[1], m[5], m[9]}, {m[2], m[6], m[10]}};
        for (int r = 0; r < 3; r++) {
            assertArrayEquals(want[r], got[r], 1e-12, new String[] {"right", "up", "back"}[r]);
        }
    }

    @Test
    void facingAPlaneLooksAlongItsAxisWithTheResetViewsUp() {
        ViewCamera c = new ViewCamera();
        c.reset(V);
        c.zoom(0.5);
        // the x plane from +x, up +y as the reset view's; the same view as VTK's azimuth 90, and unzoomed
        c.face(new double[] {2, 0, 0});
        assertSameRays(Camera.resetFor(V, 90, 0, 1), c.camera(1), 64, 64);
        // the y plane from +y: up cannot be +y, so it is the reset view's back, +z; the command line's view of it
        c.face(new double[] {0, 1, 0});
        assertAxes(new double[][] {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, c);
        assertSameRays(Camera.resetFor(V, 180, 90, 1), c.camera(1), 64, 64);
        // a body in RAS: superior up for the sagittal and coronal planes, anterior up for the axial one
        c.resetFacing(V, "RAS");
        c.face(new double[] {1, 0, 0});
        assertAxes(new double[][] {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, c);
        c.face(new double[] {0, 0, 1});
        assertAxes(new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, c);
    }

    @Test
    void theWindowFacesAPlaneAsTheCommandLineDoes() {
        // every side, and columns a hair off the poles (a header's float noise): the same rays from both
        double e = 1e-6;
        double[][] backs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {e, 1, 0}, {0, 1, e}, {0, -1, e},
            {e, -1, e}, {0.3, 0.9, 0.3}, {0.5, -0.5, 0.7}};
        for (double[] b : backs) {
            ViewCamera c = new ViewCamera();
            c.reset(V);
            c.face(b);
            assertSameRays(Camera.facing(V, b, 1.3), c.camera(1.3), 64, 48);
        }
    }

    /**
     * A body in RAS or LPS: the window's reset view is the command line's ({@link Camera#resetFor} about {@link Camera#home}),
     * from the front with superior up, and so are its faced planes; an azimuth turns about superior, as a turn of the
     * view about its up does.
     */
    @Test
    void theCommandLineSeesABodyAsTheWindowDoes() {
        for (String frame : new String[] {"RAS", "LPS", null}) {
            ViewCamera c = new ViewCamera();
            c.resetFacing(V, frame);
            double[] home = Camera.home(frame);
            // the command line's camera is Camera.resetFor about this home (CommandLineTest checks its half)
            assertSameRays(Camera.resetFor(V, 0, 0, 1, home), c.camera(1), 64, 64);
            for (double[] b : new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}}) {
                c.face(b);
                assertSameRays(Camera.facing(V, b, 1, home), c.camera(1), 64, 48);
            }
            // the window turned about its up by 30 degrees (the eye towards its right) is the command line's azimuth 30
            c.reset();
            c.rotate(new double[] {0, 1, 0}, Math.toRadians(-30));
            assertSameRays(Camera.resetFor(V, 30, 0, 1, home), c.camera(1), 64, 64);
        }
        // the front of a head in RAS: the eye anterior (+y), superior (+z) up
        Camera front = Camera.resetFor(V, 0, 0, 1, Camera.home("RAS"));
        assertTrue(front.eye()[1] > V.centre()[1] + 1, "the eye is anterior");
    }

    /**
     * A body in RAS or LPS: each plane is faced from the side a radiologist sees it, whichever way the grid stores its
     * axis (the normal given either way round), and as the command line faces it: sagittal with anterior on the left,
     * coronal and axial with the patient's right on the left, axial with anterior up. Without a frame the + side.
     */
    @Test
    void aBodysPlanesAreFacedFromTheSideARadiologistSeesThem() {
        for (String frame : new String[] {"RAS", "LPS"}) {
            // the patient's left, anterior and superior in this world frame
            double[] left = "RAS".equals(frame) ? new double[] {-1, 0, 0} : new double[] {1, 0, 0};
            double[] anterior = "RAS".equals(frame) ? new double[] {0, 1, 0} : new double[] {0, -1, 0};
            double[] superior = {0, 0, 1};
            double[] posterior = {-anterior[0], -anterior[1], -anterior[2]};
            // normal, and the view's right and up it must give
            double[][][] cases = {{left, posterior, superior}, {anterior, left, superior}, {superior, left, anterior}};
            for (double[][] k : cases) {
                for (double sign : new double[] {1, -1}) {
                    double[] n = {sign * k[0][0], sign * k[0][1], sign * k[0][2]};
                    ViewCamera c = new ViewCamera();
                    c.resetFacing(V, frame);
                    c.facePlane(n);
                    double[] m = c.modelview();
                    String what = frame + " normal " + java.util.Arrays.toString(n);
                    assertArrayEquals(k[1], new double[] {m[0], m[4], m[8]}, 1e-12, what + ": right");
                    assertArrayEquals(k[2], new double[] {m[1], m[5], m[9]}, 1e-12, what + ": up");
                    assertSameRays(Camera.facing(V, Camera.planeSide(n, frame), 1, Camera.home(frame)), c.camera(1), 64, 48);
                }
            }
        }
        // no frame: the + side of the grid's axis, as DESIGN.md's camera faces it
        ViewCamera c = new ViewCamera();
        c.resetFacing(V, null);
        c.facePlane(new double[] {-1, 0, 0});
        assertAxes(new double[][] {{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}, c);
    }

    /** A sheet (a 2D image) is the window's reset view face on, as on the command line: an axial one of a body from the feet. */
    @Test
    void theResetViewOfASheetFacesIt() {
        Volume sheet = new Volume("s", DataType.BYTE, new int[] {20, 30, 1}, new double[] {1, 1, 1}, new double[3], new float[600]);
        ViewCamera c = new ViewCamera();
        c.resetFacing(sheet, "LPS");
        double[] m = c.modelview();
        assertArrayEquals(new double[] {0, 0, -1}, new double[] {m[2], m[6], m[10]}, 1e-12, "from the feet");
        assertSameRays(Camera.resetFor(sheet, 0, 0, 1, Camera.home("LPS", sheet)), c.camera(1), 64, 64);
        c.rotate(new double[] {0, 1, 0}, 0.4);
        c.reset();
        assertArrayEquals(m, c.modelview(), 1e-12, "Reset view faces it again");
    }

    @Test
    void theResetViewIsDesignsCamera() {
        ViewCamera c = new ViewCamera();
        c.reset(V);
        assertSameRays(Camera.resetFor(V, 0, 0, 1.5), c.camera(1.5), 120, 80);
    }

    @Test
    void turningTheVolumeAboutUpIsTheOppositeAzimuth() {
        ViewCamera c = new ViewCamera();
        c.reset(V);
        c.rotate(new double[] {0, 1, 0}, Math.toRadians(-40));
        assertSameRays(Camera.resetFor(V, 40, 0, 1), c.camera(1), 64, 64);
    }

    @Test
    void zoomAndPanMoveTheEyeAndKeepTheViewDirection() {
        ViewCamera c = new ViewCamera();
        c.reset(V);
        double d0 = c.camera(1).eye()[2] - V.centre()[2];
        c.zoom(0.5);
        assertEquals(d0 / 2, c.camera(1).eye()[2] - V.centre()[2], 1e-9);
        c.pan(100, 0, 200, 200);
        Camera moved = c.camera(1);
        // dragging right by half the view height moves the volume right: the eye goes left
        double halfHeight = (d0 / 2) * Math.tan(Math.toRadians(15));
        assertEquals(V.centre()[0] - halfHeight, moved.eye()[0], 1e-9);
        assertArrayEquals(new double[] {0, 0, -1}, moved.forward(), 1e-12);
    }

    @Test
    void whatLiesAtTheCentresDepthFollowsThePointerInViewsOfAnyShape() {
        for (int[] size : new int[][] {{400, 400}, {300, 600}, {800, 400}}) {
            ViewCamera c = new ViewCamera();
            c.reset(V);
            c.rotate(new double[] {0.6, 0.8, 0}, 0.4);
            int w = size[0];
            int h = size[1];
            double aspect = w / (double) h;
            double[] before = Camera.fromGl(c.modelview(aspect), c.projection(aspect)).project(V.centre(), w, h);
            c.pan(40, -25, w, h);
            double[] after = Camera.fromGl(c.modelview(aspect), c.projection(aspect)).project(V.centre(), w, h);
            // a drag of (40, −25) pixels (y down, as the mouse reports it) moves the centre as far on screen
            assertEquals(40, after[0] - before[0], 1e-6, w + " x " + h + ": across");
            assertEquals(25, Math.abs(after[1] - before[1]), 1e-6, w + " x " + h + ": up");
        }
    }

    @Test
    void manyRotationsStayRigid() {
        ViewCamera c = new ViewCamera();
        c.reset(V);
        for (int i = 0; i < 5000; i++) {
            c.rotate(new double[] {Math.sin(i), 1, Math.cos(i * 0.7)}, 0.01);
        }
        double[] m = c.modelview();
        for (int a = 0; a < 3; a++) {
            double n = m[a] * m[a] + m[4 + a] * m[4 + a] + m[8 + a] * m[8 + a];
            assertEquals(1, n, 1e-12);
        }
        assertEquals(0, m[0] * m[1] + m[4] * m[5] + m[8] * m[9], 1e-12);
    }

    @Test
    void linkedCamerasTurnZoomAndPanTogetherEachFramingItsOwnVolume() {
        // a volume a hundred thousand times larger, as the asteroid run beside a brain
        Volume big = new Volume("big", DataType.BYTE, new int[] {10, 10, 10}, new double[] {5e4, 5e4, 5e4},
                new double[] {1e6, 0, 0}, new float[1000]);
        ViewCamera a = new ViewCamera();
        a.reset(V);
        ViewCamera b = new ViewCamera().linkedTo(a);
        b.reset(big);
        // each at its own fitted distance, about its own centre: both reset views are DESIGN.md's camera of their volume
        a.reset(V);
        assertSameRays(Camera.resetFor(V, 0, 0, 1), a.camera(1), 64, 64);
        assertSameRays(Camera.resetFor(big, 0, 0, 1), b.camera(1), 64, 64);
        // a turn and a zoom of one are the other's, in its own frame
        a.rotate(new double[] {0, 1, 0}, Math.toRadians(40));
        a.zoom(0.5);
        ViewCamera expectA = new ViewCamera();
        expectA.reset(V);
        expectA.rotate(new double[] {0, 1, 0}, Math.toRadians(40));
        expectA.zoom(0.5);
        ViewCamera expectB = new ViewCamera();
        expectB.reset(big);
        expectB.rotate(new double[] {0, 1, 0}, Math.toRadians(40));
        expectB.zoom(0.5);
        assertSameRays(expectA.camera(1), a.camera(1), 64, 64);
        assertSameRays(expectB.camera(1), b.camera(1), 64, 64);
        // a pan is a share of each one's fit: the same pixels move
        b.pan(10, 0, 100, 100);
        expectA.pan(10, 0, 100, 100);
        assertArrayEquals(expectA.modelview(), a.modelview(), 1e-9);
        // unlinked, each goes its own way
        ViewCamera alone = b.copy();
        alone.reset();
        assertArrayEquals(expectA.modelview(), a.modelview(), 1e-9, "a copy's reset leaves the pose it was copied from");
        assertEquals(true, b.linkedWith(a));
        assertEquals(false, alone.linkedWith(a));
        // a reset of one resets both, each to its own volume's view
        b.reset();
        assertSameRays(Camera.resetFor(V, 0, 0, 1), a.camera(1), 64, 64);
        assertSameRays(Camera.resetFor(big, 0, 0, 1), b.camera(1), 64, 64);
    }

    @Test
    void linkedViewsOfBodiesInOtherFramesTurnFromTheirOwnResetViews() {
        // a brain in RAS (seen from the front) beside a simulation (DESIGN.md's camera): each resets to its own view,
        // and a turn of one turns the other alike from its own; the last file's frame once set the other's reset view
        ViewCamera brain = new ViewCamera();
        brain.resetFacing(V, "RAS");
        ViewCamera sim = new ViewCamera().linkedTo(brain);
        sim.resetFacing(V, null);
        ViewCamera wantBrain = new ViewCamera();
        wantBrain.resetFacing(V, "RAS");
        ViewCamera wantSim = new ViewCamera();
        wantSim.resetFacing(V, null);
        assertArrayEquals(wantBrain.modelview(), brain.modelview(), 1e-12, "the brain from the front still");
        assertArrayEquals(wantSim.modelview(), sim.modelview(), 1e-12);
        brain.rotate(new double[] {0, 1, 0}, 0.7);
        wantBrain.rotate(new double[] {0, 1, 0}, 0.7);
        wantSim.rotate(new double[] {0, 1, 0}, 0.7);
        assertArrayEquals(wantBrain.modelview(), brain.modelview(), 1e-12);
        assertArrayEquals(wantSim.modelview(), sim.modelview(), 1e-12, "turned alike from its own reset view");
        // facing a plane of one: that one faces it with its own up; Reset view brings each back to its own
        brain.face(new double[] {1, 0, 0});
        assertAxes(new double[][] {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, brain);
        sim.reset();
        ViewCamera front = new ViewCamera();
        front.resetFacing(V, "RAS");
        assertArrayEquals(front.modelview(), brain.modelview(), 1e-12);
        // a camera linked to another keeps its own frame and reset view: linkedTo copies this one's, not the other's
        Volume big = new Volume("big", DataType.BYTE, new int[] {4, 4, 4}, new double[] {1e3, 1e3, 1e3}, new double[] {0, 0, 0},
                new float[64]);
        ViewCamera own = new ViewCamera();
        own.reset(big);
        ViewCamera relinked = own.linkedTo(brain);
        ViewCamera ownReset = new ViewCamera();
        ownReset.reset(big);
        assertArrayEquals(ownReset.modelview(), relinked.modelview(), 1e-9, "the brain's pose is at its reset; the frame is big's own");
    }

    /**
     * Linked views of files in other frames (a brain in RAS beside a simulation) each face the plane asked for, of their own
     * file, and turn together from there; Reset view takes each back to its own reset view.
     */
    @Test
    void linkedViewsOfFilesInOtherFramesEachFaceTheirOwnPlane() {
        ViewCamera brain = new ViewCamera();
        brain.resetFacing(V, "RAS");
        ViewCamera sim = new ViewCamera().linkedTo(brain);
        sim.resetFacing(V, null);
        // the axial plane (normal z in both): the brain from the feet, the simulation from +z, each face on
        brain.facePlane(new double[] {0, 0, 1});
        sim.facePlaneAlso(new double[] {0, 0, 1});
        ViewCamera wantBrain = new ViewCamera();
        wantBrain.resetFacing(V, "RAS");
        wantBrain.facePlane(new double[] {0, 0, 1});
        ViewCamera wantSim = new ViewCamera();
        wantSim.resetFacing(V, null);
        wantSim.facePlane(new double[] {0, 0, 1});
        assertArrayEquals(wantBrain.modelview(), brain.modelview(), 1e-12, "the brain faces its axial plane");
        assertArrayEquals(wantSim.modelview(), sim.modelview(), 1e-12, "and the simulation its own, not edge on");
        double[] back = {sim.modelview()[2], sim.modelview()[6], sim.modelview()[10]};
        assertEquals(1, Math.abs(back[2]), 1e-12, "the simulation is seen along z");
        // a turn of one turns both alike from their faced planes
        sim.rotate(new double[] {1, 0, 0}, 0.4);
        wantBrain.rotate(new double[] {1, 0, 0}, 0.4);
        wantSim.rotate(new double[] {1, 0, 0}, 0.4);
        assertArrayEquals(wantBrain.modelview(), brain.modelview(), 1e-12);
        assertArrayEquals(wantSim.modelview(), sim.modelview(), 1e-12);
        // a plane faced by one alone (the other not told): the other turns as before from its own reset view
        brain.facePlane(new double[] {1, 0, 0});
        ViewCamera simReset = new ViewCamera();
        simReset.resetFacing(V, null);
        assertFalse(java.util.Arrays.equals(wantSim.modelview(), sim.modelview()), "the old faced plane holds no more");
        // a view linked to a pose facing a plane starts from that plane too: a new pane of the same file, and a pane
        // relinked from a pose of its own (a file of another frame is then turned to its own plane by the window)
        sim.facePlaneAlso(new double[] {1, 0, 0});
        ViewCamera newPane = brain.linkedTo(brain);
        assertArrayEquals(brain.modelview(), newPane.modelview(), 1e-12, "a new pane of the same file faces the plane with it");
        ViewCamera ownPose = brain.copy();
        ownPose.reset();
        ViewCamera relinked = ownPose.linkedTo(brain);
        assertArrayEquals(brain.modelview(), relinked.modelview(), 1e-12, "relinked: the plane the others face");
        // Reset view: each to its own reset view
        brain.reset();
        ViewCamera front = new ViewCamera();
        front.resetFacing(V, "RAS");
        assertArrayEquals(front.modelview(), brain.modelview(), 1e-12);
        assertArrayEquals(simReset.modelview(), sim.modelview(), 1e-12);
    }
}
