package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/**
 * The shading the ray functions apply, {@link Frame#lighting}, against DESIGN.md's formula: light at
 * the eye, two-sided, Blinn-Phong's lobe (N·H)^n = (N·V)^n, and a fade by gradient magnitude towards
 * k_a + k_d. (Phong holds only the coefficients; no twin of this formula exists for a test to pass on.)
 */
class LightingTest {
    /** A ramp of slope 10 along x: the frame's largest gradient magnitude is 10. */
    private static Frame frame(Phong p) {
        int n = 6;
        float[] v = new float[n * n * n];
        for (int i = 0; i < v.length; i++) {
            v[i] = 10 * (i % n);
        }
        Volume vol = new Volume("ramp", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
        Scene scene = RenderTestSupport.scene(vol, TransferFunction.greyRamp(0, 50), true);
        assertEquals(10, scene.gradient().maxMagnitude(), 1e-3);
        return new Frame(scene, Camera.resetFor(vol, 0, 0, 1), RenderSettings.builder().shading(true).phong(p).build(), 8, 8);
    }

    /** The gradient of magnitude {@code m} at {@code angleDeg} to the unit direction d, in the plane of d and a perpendicular. */
    private static float[] light(Frame f, double m, double angleDeg, float[] d, float[] perp) {
        double a = Math.toRadians(angleDeg);
        float gx = (float) (m * (Math.cos(a) * d[0] + Math.sin(a) * perp[0]));
        float gy = (float) (m * (Math.cos(a) * d[1] + Math.sin(a) * perp[1]));
        float gz = (float) (m * (Math.cos(a) * d[2] + Math.sin(a) * perp[2]));
        float[] out = new float[2];
        f.lighting(gx, gy, gz, d[0], d[1], d[2], out);
        return out;
    }

    private static final float[] DIR = normalised(0.3f, -0.5f, -0.81f);
    private static final float[] PERP = normalised(0.5f, 0.3f, 0f);

    private static float[] normalised(float x, float y, float z) {
        float n = (float) Math.sqrt(x * x + y * y + z * z);
        return new float[] {x / n, y / n, z / n};
    }

    @Test
    void anObliqueNormalGetsTheBlinnPhongLobeOfItsAngleTwoSided() {
        assertEquals(0, DIR[0] * PERP[0] + DIR[1] * PERP[1] + DIR[2] * PERP[2], 1e-6);
        for (double n : new double[] {10, 3, 40}) {
            Phong p = new Phong(0.1, 0.7, 0.2, n);
            Frame f = frame(p);
            for (double angle : new double[] {0, 17, 33, 50, 75, 89}) {
                double c = Math.cos(Math.toRadians(angle));
                // both orientations of the normal: towards the eye and away from it (two-sided)
                for (double sign : new double[] {1, -1}) {
                    float[] l = light(f, sign * 10, angle, DIR, PERP);
                    String what = "n = " + n + ", angle " + angle + ", sign " + sign;
                    assertEquals(p.ambient() + p.diffuse() * c, l[0], 1e-5, "diffuse, " + what);
                    // the table of 1024 entries: within 0.5 / 1023 · n of the exact c^n, times k_s
                    assertEquals(p.specular() * Math.pow(c, n), l[1], p.specular() * 0.5 / 1023 * n + 1e-6, "specular, " + what);
                }
            }
        }
    }

    @Test
    void theLobeIsNotPhongsReflectionLobe() {
        // at 20°, (N·V)^10 = 0.539 but (V·R)^10 = (2 cos² − 1)^10 = 0.125: the VTK anchor's choice is the first
        Frame f = frame(Phong.DEFAULT);
        float[] l = light(f, 10, 20, DIR, PERP);
        double c = Math.cos(Math.toRadians(20));
        assertEquals(0.2 * Math.pow(c, 10), l[1], 2e-3);
        assertTrue(Math.abs(l[1] - 0.2 * Math.pow(2 * c * c - 1, 10)) > 0.05);
    }

    @Test
    void weakGradientsFadeContinuouslyTowardsAFaceLitHeadOn() {
        Phong p = Phong.DEFAULT;
        Frame f = frame(p);
        // a colour of 0.6 on a face towards the light: 0.6 (k_a + k_d) + k_s
        double faceOn = 0.6 * (p.ambient() + p.diffuse()) + p.specular();
        for (double angle : new double[] {0, 40, 80}) {
            float[] prev = null;
            // magnitudes from 0 to twice the fade's end (0.01 of the largest, 10 here), in fine steps
            for (int i = 0; i <= 400; i++) {
                double m = i * 2 * Frame.SHADING_FADE * 10 / 400;
                float[] l = light(f, m, angle, DIR, PERP);
                double lit = 0.6 * l[0] + l[1];
                assertTrue(lit <= faceOn + 1e-6, "never brighter than a face towards the light: " + m);
                assertTrue(lit >= 0.6 * p.ambient() - 1e-6);
                if (prev != null) {
                    // continuous: a step of 1/200 of the fade's width moves the result by at most that much of the span
                    assertEquals(prev[0], l[0], 0.7 / 200 + 1e-5, "diffuse jumps at " + m);
                    assertEquals(prev[1], l[1], 0.2 / 200 + 1e-5, "specular jumps at " + m);
                }
                prev = l;
            }
        }
        // no gradient: k_a + k_d and no highlight; half way through the fade: half of each
        float[] zero = new float[2];
        f.lighting(0, 0, 0, DIR[0], DIR[1], DIR[2], zero);
        assertEquals(p.ambient() + p.diffuse(), zero[0], 1e-6);
        assertEquals(0, zero[1], 1e-9);
        double c = Math.cos(Math.toRadians(60));
        float[] half = light(f, 0.5 * Frame.SHADING_FADE * 10, 60, DIR, PERP);
        assertEquals(p.ambient() + p.diffuse() * (0.5 * c + 0.5), half[0], 1e-4);
        assertEquals(0.5 * p.specular() * Math.pow(c, 10), half[1], 1e-3);
    }

    @Test
    void aUnitNormalIsLitAsAStrongGradientOfItsDirection() {
        // a cut face's normal is lit as the gradient of the frame's largest magnitude (10) along it: no fade
        Frame f = frame(new Phong(0.1, 0.7, 0.2, 12));
        java.util.Random r = new java.util.Random(5);
        float[] a = new float[2];
        float[] b = new float[2];
        for (int k = 0; k < 100; k++) {
            float[] n = unit(r);
            float[] d = unit(r);
            f.lightingUnit(n[0], n[1], n[2], d[0], d[1], d[2], a);
            f.lighting(10 * n[0], 10 * n[1], 10 * n[2], d[0], d[1], d[2], b);
            assertEquals(b[0], a[0], 1e-5, "diffuse and ambient");
            assertEquals(b[1], a[1], 1e-5, "specular");
        }
    }

    private static float[] unit(java.util.Random r) {
        double x = r.nextGaussian();
        double y = r.nextGaussian();
        double z = r.nextGaussian();
        double m = Math.sqrt(x * x + y * y + z * z);
        return new float[] {(float) (x / m), (float) (y / m), (float) (z / m)};
    }
}
