package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.GradientVolume;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/**
 * A renderer keeps the last frame's empty blocks for the next when they were made for the same bounds,
 * transfer function, widgets or isovalues: after each change, its image must be a fresh renderer's.
 */
class EmptyBlockCacheTest {
    private static TransferFunction band(double lo, double hi) {
        return new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)), new ControlPoint(lo, new TFColor(1, 0.5, 0.2, 0)),
                new ControlPoint(0.5 * (lo + hi), new TFColor(1, 0.8, 0.6, 0.4)), new ControlPoint(hi, new TFColor(1, 1, 1, 0)),
                new ControlPoint(2000, new TFColor(0, 0, 0, 0))));
    }

    private static int[] fresh(Scene scene, Camera cam, RenderSettings s) {
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            return r.render(scene, cam, 48, 48, s).argb();
        }
    }

    @Test
    void everyChangeOfWhatMakesBlocksEmptyGivesAFreshRenderersImage() {
        Volume a = Phantoms.sheppLoganHead(40);
        // the Marschner-Lobb signal scaled to the phantom's range, so that one function shows parts of both
        float[] ml = Phantoms.marschnerLobb(40).values().clone();
        for (int i = 0; i < ml.length; i++) {
            ml[i] *= 1000;
        }
        Volume b = new Volume("ml", volvis.volume.DataType.FLOAT, new int[] {40, 40, 40}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, ml);
        GradientVolume ga = GradientVolume.of(a);
        GradientVolume gb = GradientVolume.of(b);
        Camera cam = Camera.resetFor(a, 30, 20, 1);
        TransferFunction2D w1 = new TransferFunction2D(List.of(new TriangleWidget(1000, 2, 0.8, 1, 0.9, 0.7)));
        TransferFunction2D w2 = new TransferFunction2D(List.of(new TriangleWidget(200, 2, 0.8, 1, 0.9, 0.7)));
        Scene[] scenes = {
            new Scene(a, ga, band(900, 1100), w1),
            new Scene(a, ga, band(100, 300), w1),
            new Scene(a, ga, band(100, 300), w2),
            new Scene(b, gb, band(100, 300), w2),
            new Scene(b, gb, band(500, 900), w2),
        };
        List<RenderSettings> settings = List.of(
                RenderSettings.builder().mode(RenderMode.COMPOSITE).build(),
                RenderSettings.builder().mode(RenderMode.TF2D).build(),
                RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(Isosurface.at(1000))).build(),
                RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(Isosurface.at(200))).build(),
                RenderSettings.builder().mode(RenderMode.ISO).isosurfaces(List.of(Isosurface.at(600))).build());
        try (RaycastRenderer one = new RaycastRenderer(2)) {
            for (RenderSettings s : settings) {
                for (Scene scene : scenes) {
                    int[] kept = one.render(scene, cam, 48, 48, s).argb();
                    assertArrayEquals(fresh(scene, cam, s), kept, s.mode() + " on " + scene.volume().name());
                }
            }
            // isovalues changing under one scene
            for (RenderSettings s : settings.subList(2, 5)) {
                int[] kept = one.render(scenes[0], cam, 48, 48, s).argb();
                assertArrayEquals(fresh(scenes[0], cam, s), kept, s.isosurfaces().toString());
            }
        }
    }
}
