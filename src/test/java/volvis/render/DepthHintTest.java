package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/** MIP's depth hint: which sample of the next ray lies where the last ray had its maximum, and that it changes no pixel. */
class DepthHintTest {
    private static Ray ray(double tEnter, int samples) {
        Ray r = new Ray();
        r.tEnter = tEnter;
        r.samples = samples;
        return r;
    }

    @Test
    void theHintIsTheNextRaysSampleNearestTheLastMaximumsDistance() {
        Volume v = Phantoms.sheppLoganHead(16);
        Scene scene = RenderTestSupport.scene(v, TransferFunction.defaultFor(v), false);
        Frame f = new Frame(scene, Camera.resetFor(v, 0, 0, 1), RenderSettings.builder().mode(RenderMode.MIP).step(0.25).build(), 8, 8);
        DepthHint h = new DepthHint(f);
        assertEquals(-1, h.sampleOf(ray(3, 40)), "no hint before a maximum");
        h.record(ray(3, 40), 10);
        // 3 + 10 * 0.25 = 5.5 from the eye: sample 10 of the same ray, 6 of a ray entering at 4, 2 (rounded) of one at 5.05
        assertEquals(10, h.sampleOf(ray(3, 40)));
        assertEquals(6, h.sampleOf(ray(4, 40)));
        assertEquals(2, h.sampleOf(ray(5.05, 40)));
        assertEquals(-1, h.sampleOf(ray(5.7, 40)), "a ray entering past the distance has no sample there");
        assertEquals(-1, h.sampleOf(ray(0, 22)), "nor one ending before it (sample 22 of 22)");
        assertEquals(21, h.sampleOf(ray(0.25, 22)), "its last sample is");
        // half a step before the first sample rounds to it: 5.5 is exactly half of 0.25 before 5.625
        assertEquals(0, h.sampleOf(ray(5.625, 40)), "the first sample, at half a step's distance");
        assertEquals(-1, h.sampleOf(ray(5.6251, 40)), "just past half a step, none");
        h.record(ray(1, 5), -1);
        assertEquals(10, h.sampleOf(ray(3, 40)), "a ray without a sample leaves the hint");
        h.record(ray(7, 5), 0);
        assertEquals(4, h.sampleOf(ray(6, 40)), "a maximum at a ray's first sample is recorded: 7 from the eye");
    }

    /**
     * A bright point behind a dim slab: every ray's maximum is at the point's depth or in the slab, so each next
     * ray starts from the last one's; the image is the one without skipping (and so without hints), pixel for pixel.
     */
    @Test
    void mipWithTheHintGivesTheImageWithout() {
        int n = 33;
        float[] values = new float[n * n * n];
        java.util.Random r = new java.util.Random(4);
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < n; j++) {
                for (int i = 0; i < n; i++) {
                    double d = Math.sqrt((i - 16.0) * (i - 16) + (j - 16.0) * (j - 16) + (k - 22.0) * (k - 22));
                    values[i + n * (j + n * k)] = (float) ((k > 6 && k < 12 ? 40 + 10 * r.nextFloat() : 0) + Math.max(0, 200 - 30 * d));
                }
            }
        }
        Volume v = new Volume("slab and point", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, values);
        Scene scene = RenderTestSupport.scene(v, TransferFunction.defaultFor(v), false);
        try (RaycastRenderer hinted = new RaycastRenderer(1); RaycastRenderer plain = new RaycastRenderer(1)) {
            plain.setSkipping(false);
            for (double[] view : new double[][] {{0, 0}, {0, 180}, {35, 20}, {200, -60}}) {
                Camera cam = Camera.resetFor(v, view[0], view[1], 1);
                RenderSettings s = RenderSettings.builder().mode(RenderMode.MIP).step(0.37).build();
                assertArrayEquals(plain.render(scene, cam, 40, 40, s).argb(), hinted.render(scene, cam, 40, 40, s).argb(),
                        "azimuth " + view[0] + ", elevation " + view[1]);
            }
        }
    }
}
