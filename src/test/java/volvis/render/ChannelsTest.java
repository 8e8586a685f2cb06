package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/**
 * Compositing treats red, green and blue alike: each channel of an image under a coloured transfer function
 * is the image under the grey function of that channel's values, shaded or not, through cut faces too.
 * (Most image tests read one channel of grey functions, so a slip in one channel's line passed them.)
 */
class ChannelsTest {
    private static TransferFunction coloured() {
        return new TransferFunction(List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)), new ControlPoint(150, new TFColor(0.9, 0.4, 0.2, 0.05)),
                new ControlPoint(600, new TFColor(0.3, 0.8, 0.5, 0.2)), new ControlPoint(1200, new TFColor(1, 0.9, 0.1, 0.6))));
    }

    /** The function with every point's colour (c, c, c), c its colour's channel {@code ch} (0 red, 1 green, 2 blue). */
    private static TransferFunction grey(TransferFunction tf, int ch) {
        List<ControlPoint> pts = new ArrayList<>();
        for (ControlPoint p : tf.points()) {
            TFColor c = p.color();
            double x = ch == 0 ? c.r() : ch == 1 ? c.g() : c.b();
            pts.add(new ControlPoint(p.value(), new TFColor(x, x, x, c.a())));
        }
        return new TransferFunction(pts);
    }

    @Test
    void eachChannelIsTheGreyImageOfItsValues() {
        Volume v = Phantoms.sheppLoganHead(40);
        Scene colour = RenderTestSupport.scene(v, coloured(), true);
        Camera cam = Camera.resetFor(v, 40, 25, 1);
        try (RaycastRenderer r = new RaycastRenderer(2)) {
            for (boolean shading : new boolean[] {false, true}) {
                for (CropBox crop : new CropBox[] {CropBox.FULL, new CropBox(0, 0.55, 0, 1, 0, 1)}) {
                    RenderSettings s = RenderSettings.builder().mode(RenderMode.COMPOSITE).shading(shading).crop(crop).jitter(0).build();
                    int[] c = r.render(colour, cam, 48, 48, s).argb();
                    int lit = 0;
                    for (int ch = 0; ch < 3; ch++) {
                        Scene g = new Scene(v, colour.gradient(), grey(coloured(), ch), colour.transferFunction2D());
                        int[] gi = r.render(g, cam, 48, 48, s).argb();
                        int shift = 16 - 8 * ch;
                        for (int p = 0; p < c.length; p++) {
                            int want = (gi[p] >> 8) & 0xFF;
                            assertEquals(want, (c[p] >> shift) & 0xFF, "channel " + ch + " pixel " + p + (shading ? " shaded" : "") + " " + crop);
                            lit += want > 10 ? 1 : 0;
                        }
                    }
                    assertTrue(lit > 500, "an image to compare: " + lit);
                }
            }
        }
    }
}
