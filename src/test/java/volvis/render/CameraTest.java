package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Volume;

class CameraTest {
    private static final Volume BOX = new Volume("b", DataType.BYTE, new int[] {11, 21, 5}, new double[] {2, 1, 3},
            new double[] {-4, 2, 7}, new float[11 * 21 * 5]);

    @Test
    void resetPutsTheEyeOnPlusZAtTheFittingDistance() {
        Camera c = Camera.resetFor(BOX, 0, 0, 1);
        double[] centre = BOX.centre();
        double radius = 0.5 * Math.sqrt(20 * 20 + 20 * 20 + 12 * 12);
        double d = radius / Math.sin(Math.toRadians(15));
        assertArrayEquals(new double[] {centre[0], centre[1], centre[2] + d}, c.eye(), 1e-9);
        assertArrayEquals(new double[] {0, 0, -1}, c.forward(), 1e-12);
        assertArrayEquals(new double[] {0, 1, 0}, c.up(), 1e-12);
        // the centre projects to the image centre; pixel (x, y) looks through DESIGN.md's direction
        assertArrayEquals(new double[] {50, 50}, c.project(centre, 100, 100), 1e-9);
        double[] dir = new double[3];
        c.rayDirection(0, 0, 100, 100, dir);
        double t = Math.tan(Math.toRadians(15));
        double[] want = {(2 * 0.5 / 100 - 1) * t, (1 - 2 * 0.5 / 100) * t, -1};
        double n = Math.sqrt(want[0] * want[0] + want[1] * want[1] + 1);
        assertArrayEquals(new double[] {want[0] / n, want[1] / n, want[2] / n}, dir, 1e-12);
    }

    @Test
    void azimuthAndElevationPlaceTheEyeAsDesignSays() {
        double th = Math.toRadians(30);
        double ph = Math.toRadians(20);
        Camera c = Camera.resetFor(BOX, 30, 20, 1);
        double d = Camera.fitDistance(Camera.boundingRadius(BOX), 30);
        double[] centre = BOX.centre();
        assertArrayEquals(new double[] {centre[0] + d * Math.cos(ph) * Math.sin(th), centre[1] + d * Math.sin(ph),
            centre[2] + d * Math.cos(ph) * Math.cos(th)}, c.eye(), 1e-9);
        assertArrayEquals(new double[] {50, 50}, c.project(centre, 100, 100), 1e-9);
    }

    @Test
    void theCameraFromItsOwnGlMatricesCastsTheSameRays() {
        Camera c = Camera.resetFor(BOX, 73, -41, 1.6);
        Camera gl = Camera.fromGl(c.glModelview(), c.glProjection(1, 1000));
        assertArrayEquals(c.eye(), gl.eye(), 1e-9);
        double[] a = new double[3];
        double[] b = new double[3];
        for (int y = 0; y < 50; y += 7) {
            for (int x = 0; x < 80; x += 9) {
                c.rayDirection(x, y, 80, 50, a);
                gl.rayDirection(x, y, 80, 50, b);
                assertArrayEquals(a, b, 1e-12);
            }
        }
        // a point projected with the OpenGL matrices lands where the camera projects it
        double[] p = {3, 9, 12};
        double[] mv = c.glModelview();
        double[] pr = c.glProjection(1, 1000);
        double[] eyeSpace = new double[4];
        for (int r = 0; r < 4; r++) {
            eyeSpace[r] = mv[r] * p[0] + mv[4 + r] * p[1] + mv[8 + r] * p[2] + mv[12 + r];
        }
        double[] clip = new double[4];
        for (int r = 0; r < 4; r++) {
            clip[r] = pr[r] * eyeSpace[0] + pr[4 + r] * eyeSpace[1] + pr[8 + r] * eyeSpace[2] + pr[12 + r] * eyeSpace[3];
        }
        double ndcX = clip[0] / clip[3];
        double ndcY = clip[1] / clip[3];
        double[] q = c.project(p, 80, 50);
        assertEquals((ndcX + 1) * 40, q[0], 1e-9);
        assertEquals((1 - ndcY) * 25, q[1], 1e-9);
    }
}
