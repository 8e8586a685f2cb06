package volvis.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.BlockBounds;
import volvis.volume.GradientVolume;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/**
 * A renderer keeps the last frame's empty blocks for the next when they were made for the same bounds,
 * transfer function, widgets or isovalues: after each change, its image must be a fresh renderer's.
 */
class EmptyBlockCacheTest {
    private static TransferFunction band(double lo, double hi) {
        return band(lo, hi, 1);
    }

    /** {@link #band(double, double)} with every point's value times {@code k}: the same opacity table over another range. */
    private static TransferFunction band(double lo, double hi, double k) {
        return new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)), new ControlPoint(k * lo, new TFColor(1, 0.5, 0.2, 0)),
                new ControlPoint(k * 0.5 * (lo + hi), new TFColor(1, 0.8, 0.6, 0.4)), new ControlPoint(k * hi, new TFColor(1, 1, 1, 0)),
                new ControlPoint(k * 2000, new TFColor(0, 0, 0, 0))));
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
            // the same opacities over a fifth of the range, the phantom's 200s instead of its 1000s (found by review:
            // the cache once took them for the same function)
            new Scene(a, ga, band(900, 1100, 0.2), w1),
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
    /**
     * Each key holds only for what it was made from: the same bounds object and the same opacities, widgets and
     * gradient bounds, or isovalues; never for another kind of key whose numbers happen to be the same.
     */
    @Test
    void aKeyMatchesOnlyWhatItWasMadeFrom() {
        Volume a = Phantoms.sheppLoganHead(24);
        Volume b = Phantoms.sheppLoganHead(24);
        BlockBounds ba = a.blockBounds();
        BlockBounds bb = b.blockBounds();
        TransferFunction.Table table = band(100, 300).table();
        float[] alpha = table.opacityForStep(1);
        float[] otherAlpha = band(900, 1100).table().opacityForStep(1);
        EmptyBlocks oneD = EmptyBlocks.of(ba, table, alpha);
        assertTrue(oneD.isFor(ba, table, alpha.clone()));
        assertFalse(oneD.isFor(bb, table, alpha), "another volume's bounds");
        assertFalse(oneD.isFor(ba, table, otherAlpha), "other opacities");
        TransferFunction.Table wider = band(100, 300, 0.2).table();
        assertArrayEquals(alpha, wider.opacityForStep(1), "the same opacities");
        assertFalse(oneD.isFor(ba, wider, alpha), "the same opacities over another range");

        float[] iso = {200, 1000};
        EmptyBlocks isoBlocks = EmptyBlocks.ofIsovalues(ba, iso);
        assertTrue(isoBlocks.isForIsovalues(ba, iso.clone()));
        assertFalse(isoBlocks.isForIsovalues(bb, iso), "another volume's bounds");
        assertFalse(isoBlocks.isForIsovalues(ba, new float[] {200, 1001}), "other isovalues");
        // the same numbers as a key of another kind: the opacity table read as isovalues, and back
        assertFalse(oneD.isForIsovalues(ba, alpha), "opacities taken for isovalues");
        assertFalse(EmptyBlocks.ofIsovalues(ba, alpha).isFor(ba, table, alpha), "isovalues taken for opacities");

        float[] g = GradientVolume.of(a).blockMaxMagnitude();
        TransferFunction2D.Packed w = new TransferFunction2D(List.of(new TriangleWidget(1000, 2, 0.8, 1, 0.9, 0.7))).pack();
        TransferFunction2D.Packed otherW = new TransferFunction2D(List.of(new TriangleWidget(200, 2, 0.8, 1, 0.9, 0.7))).pack();
        EmptyBlocks twoD = EmptyBlocks.of2D(ba, g, w);
        assertTrue(twoD.isFor2D(ba, g, new TransferFunction2D(List.of(new TriangleWidget(1000, 2, 0.8, 1, 0.9, 0.7))).pack()));
        assertFalse(twoD.isFor2D(bb, g, w), "another volume's bounds");
        assertFalse(twoD.isFor2D(ba, g.clone(), w), "another gradient's bounds");
        assertFalse(twoD.isFor2D(ba, g, otherW), "other widgets");
        // a key of 2D widgets is three numbers a widget: as opacities it holds for nothing
        float[] asNumbers = {1000, 2, 0.8f};
        assertFalse(twoD.isFor(ba, table, asNumbers));
        assertFalse(twoD.isForIsovalues(ba, asNumbers));
        assertFalse(oneD.isFor2D(ba, g, w));
        assertFalse(isoBlocks.isFor2D(ba, g, w));
    }
}
