package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The camera's frame as DESIGN.md states it: +x right, +y up, looking down −z, a 30° vertical field. */
class CameraFrameTest {
    private static final Volume BOX = new Volume("box", DataType.FLOAT, new int[] {5, 7, 9}, new double[] {1, 1, 1},
            new double[] {0, 0, 0}, new float[5 * 7 * 9]);

    @Test
    void theDefaultViewLooksDownMinusZWithXRightAndYUp() {
        Camera c = Camera.resetFor(BOX, 0, 0, 2);
        assertArrayEquals(new double[] {0, 0, -1}, c.forward(), 1e-12);
        assertArrayEquals(new double[] {0, 1, 0}, c.up(), 1e-12);
        assertArrayEquals(new double[] {1, 0, 0}, c.right(), 1e-12);
        assertEquals(Math.tan(Math.toRadians(15)), c.tanHalfFovY(), 1e-12);
        assertEquals(2 * Math.tan(Math.toRadians(15)), c.tanHalfFovX(), 1e-12, "aspect 2");
    }

    @Test
    void fromAboveAndFromBelowTheFrameStaysRightHanded() {
        for (double elevation : new double[] {90, -90, 45}) {
            Camera c = Camera.resetFor(BOX, 30, elevation, 1);
            double[] f = c.forward();
            double[] u = c.up();
            double[] r = c.right();
            // right = forward x up
            assertArrayEquals(new double[] {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2], f[0] * u[1] - f[1] * u[0]}, r, 1e-9,
                    "elevation " + elevation);
            assertEquals(-Math.sin(Math.toRadians(elevation)), f[1], 1e-9, "looking down from above, up from below");
        }
    }
}
