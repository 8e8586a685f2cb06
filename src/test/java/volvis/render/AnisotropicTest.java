package volvis.render;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

class AnisotropicTest {
    @Test
    void theImageCoversExactlyThePixelsWhoseRaysHitTheWorldBox() {
        int[] dims = {8, 9, 12};
        double[] spacing = {3.2, 2.0, 1.5};
        double[] origin = {-7, 4, 100};
        float[] vals = new float[8 * 9 * 12];
        Arrays.fill(vals, 1f);
        Volume v = new Volume("ones", DataType.FLOAT, dims, spacing, origin, vals);
        Scene scene = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 1), false);
        for (double az : new double[] {0, 33, 90, 200}) {
            Camera cam = Camera.resetFor(v, az, 25, 1);
            int size = 80;
            RenderResult img;
            try (RaycastRenderer r = new RaycastRenderer(2)) {
                img = r.render(scene, cam, size, size, RenderSettings.builder().mode(RenderMode.MIP).colourMap(ColourMap.TRANSFER_FUNCTION).build());
            }
            int mismatches = 0;
            int hits = 0;
            double[] dir = new double[3];
            double[] eye = cam.eye();
            for (int y = 0; y < size; y++) {
                for (int x = 0; x < size; x++) {
                    cam.rayDirection(x, y, size, size, dir);
                    double[] span = RenderTestSupport.clip(v, eye, dir);
                    double tNear = span[0];
                    double tFar = span[1];
                    // a ray that grazes an edge by less than a sample may or may not find a sample inside
                    boolean hit = tFar - tNear > 0.5 * 1.5;
                    boolean miss = !(tFar >= tNear);
                    boolean lit = (img.pixel(x, y) & 0xFF) > 0;
                    if (hit) {
                        hits++;
                    }
                    if ((hit && !lit) || (miss && lit)) {
                        mismatches++;
                    }
                }
            }
            assertTrue(hits > 500, "the box covers a good part of the image at azimuth " + az);
            assertTrue(mismatches == 0, mismatches + " pixels disagree with the world-space box at azimuth " + az);
        }
    }
}
