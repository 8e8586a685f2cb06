package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

class CompositingTest {
    @Test
    void homogeneousSlabGivesTheClosedFormColour() {
        // 11^3 voxels, so the centre ray runs along -z through 10 world units; step 0.3 gives 34 samples
        Volume v = RenderTestSupport.constant(11, 500);
        double alpha = 0.2;
        double step = 0.3;
        double[] c = {0.9, 0.5, 0.25};
        Scene scene = RenderTestSupport.scene(v, RenderTestSupport.flat(c[0], c[1], c[2], alpha), false);
        RenderSettings s = RenderSettings.builder().step(step).earlyTermination(1.0).build();
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            RenderResult img = r.render(scene, Camera.resetFor(v, 0, 0, 1), 11, 11, s);
            int n = (int) Math.floor(10 / step) + 1;
            double corrected = 1 - Math.pow(1 - alpha, step);
            double accumulated = 1 - Math.pow(1 - corrected, n);
            int px = img.pixel(5, 5);
            assertEquals((double) Math.round(255 * c[0] * accumulated), Pixels.red(px), 0.5 + 1e-9);
            assertEquals((double) Math.round(255 * c[1] * accumulated), Pixels.green(px), 0.5 + 1e-9);
            assertEquals((double) Math.round(255 * c[2] * accumulated), Pixels.blue(px), 0.5 + 1e-9);
            // the opacity correction makes the result independent of the step: α per world unit
            RenderResult fine = r.render(scene, Camera.resetFor(v, 0, 0, 1), 11, 11, s.toBuilder().step(step / 3).build());
            double perUnit = 1 - Math.pow(1 - alpha, 10);
            assertEquals(255 * c[0] * perUnit, Pixels.red(fine.pixel(5, 5)), 2.0);
        }
    }

    @Test
    void frontToBackWithEarlyTerminationMatchesTheBackToFrontRecursion() {
        int n = 24;
        Random rnd = new Random(3);
        float[] vals = new float[n * n * n];
        for (int i = 0; i < vals.length; i++) {
            vals[i] = rnd.nextFloat() * 255;
        }
        Volume v = new Volume("noise", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1.5, 0.75}, new double[] {3, -2, 1}, vals);
        TransferFunction tf = new TransferFunction(List.of(
                new ControlPoint(0, new TFColor(0.1, 0.2, 0.9, 0.0)),
                new ControlPoint(100, new TFColor(0.9, 0.3, 0.1, 0.3)),
                new ControlPoint(255, new TFColor(1, 1, 0.5, 0.9))));
        Scene scene = RenderTestSupport.scene(v, tf, false);
        double threshold = 0.997; // 1 - threshold < 1/255: what termination leaves out stays below one level
        double step = 0.4;
        RenderSettings s = RenderSettings.builder().step(step).earlyTermination(threshold).build();
        Camera cam = Camera.resetFor(v, 30, 20, 1);
        int size = 40;
        TransferFunction.Table table = tf.table();
        float[] alphaLut = table.opacityForStep(step);
        int terminated = 0;
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            RenderResult img = r.render(scene, cam, size, size, s);
            double[] dir = new double[3];
            double[] eye = cam.eye();
            for (int y = 0; y < size; y++) {
                for (int x = 0; x < size; x++) {
                    cam.rayDirection(x, y, size, size, dir);
                    // the renderer's ray runs through the box shrunk by RaycastRenderer.INSET voxels
                    double[] span = RenderTestSupport.clip(v, eye, dir, RaycastRenderer.INSET);
                    double tNear = span[0];
                    double tFar = span[1];
                    double cr = 0;
                    double transparency = 1;
                    if (tFar >= tNear) {
                        int count = (int) Math.floor((tFar - tNear) / step) + 1;
                        // back to front: C_i = α_i c_i + (1 − α_i) C_{i−1}, from the farthest sample
                        for (int k = count - 1; k >= 0; k--) {
                            double t = tNear + k * step;
                            float val = v.sampleTrilinear(eye[0] + t * dir[0], eye[1] + t * dir[1], eye[2] + t * dir[2]);
                            int i = table.index(val);
                            double a = alphaLut[i];
                            cr = a * table.r[i] + (1 - a) * cr;
                            transparency *= 1 - a;
                        }
                    }
                    if (1 - transparency > threshold) {
                        terminated++;
                    }
                    // within one grey level of the reference's own 8-bit value
                    assertEquals((double) Math.round(255 * cr), Pixels.red(img.pixel(x, y)), 1.0, "pixel " + x + ", " + y);
                }
            }
        }
        assertTrue(terminated > 100, "enough rays reach the threshold to exercise early termination: " + terminated);
    }

    @Test
    void shadingAFaceOnSlabGivesAmbientPlusDiffusePlusSpecular() {
        // a slab z >= 5 of value 1000 in a 11^3 volume: seen from +z its front face has normals along the view
        int n = 11;
        float[] vals = new float[n * n * n];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    vals[i + n * (j + n * k)] = k <= 5 ? 1000 : 0;
                }
            }
        }
        Volume v = new Volume("slab", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, vals);
        TransferFunction tf = new TransferFunction(List.of(new ControlPoint(0, new TFColor(0.5, 0.5, 0.5, 0)),
                new ControlPoint(499, new TFColor(0.5, 0.5, 0.5, 0)), new ControlPoint(500, new TFColor(0.5, 0.5, 0.5, 1)),
                new ControlPoint(1000, new TFColor(0.5, 0.5, 0.5, 1))));
        Scene scene = RenderTestSupport.scene(v, tf, true);
        Phong p = Phong.DEFAULT;
        RenderSettings s = RenderSettings.builder().step(0.1).shading(true).earlyTermination(1.0).build();
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            RenderResult img = r.render(scene, Camera.resetFor(v, 0, 0, 1), 11, 11, s);
            double expected = 0.5 * (p.ambient() + p.diffuse()) + p.specular();
            assertEquals(255 * expected, Pixels.red(img.pixel(5, 5)), 1.0);
        }
    }
    /**
     * The threshold itself stops compositing: a constant volume of opacity 0.5 per sample (step 1, so no correction
     * changes it) with the threshold 0.5 stops after the first sample, C = 0.5 c, in the 1D and the 2D transfer
     * function's compositing alike (a widget at the volume's value, where |∇f| = 0 gives its full opacity).
     */
    @Test
    void reachingTheThresholdExactlyStops() {
        Volume v = RenderTestSupport.constant(11, 500);
        Scene scene = new Scene(v, volvis.volume.GradientVolume.of(v), RenderTestSupport.flat(1, 0.6, 0.2, 0.5),
                new volvis.tf.TransferFunction2D(List.of(new volvis.tf.TriangleWidget(500, 10, 0.5, 1, 0.6, 0.2))));
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (RenderMode mode : new RenderMode[] {RenderMode.COMPOSITE, RenderMode.TF2D}) {
                RenderSettings s = RenderSettings.builder().mode(mode).step(1).jitter(0).earlyTermination(0.5).build();
                int px = r.render(scene, Camera.resetFor(v, 0, 0, 1), 11, 11, s).pixel(5, 5);
                assertEquals(Pixels.channel(0.5f), Pixels.red(px), mode.toString());
                assertEquals(Pixels.channel(0.3f), Pixels.green(px), mode.toString());
                assertEquals(Pixels.channel(0.1f), Pixels.blue(px), mode.toString());
            }
        }
    }
}
