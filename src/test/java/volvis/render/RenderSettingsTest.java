package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The settings' edges (each limit itself accepted, one past it refused), builders and the modes' names. */
class RenderSettingsTest {
    private static final RenderSettings D = RenderSettings.defaults();

    @Test
    void eachLimitIsAcceptedAndOnePastItRefused() {
        assertEquals(0, D.toBuilder().step(0).build().step(), "0: the default step");
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().step(-1e-9).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().step(Double.NaN).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().step(Double.POSITIVE_INFINITY).build());
        assertEquals(0, D.toBuilder().jitter(0).build().jitter());
        assertEquals(1, D.toBuilder().jitter(1).build().jitter());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().jitter(-0.01).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().jitter(1.01).build());
        assertEquals(1, D.toBuilder().earlyTermination(1).build().earlyTermination());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().earlyTermination(0).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().earlyTermination(1.01).build());
        assertEquals(1, D.toBuilder().jump(1).build().jump());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().jump(0).build());
        assertEquals(1, D.toBuilder().interactiveStepFactor(1).build().interactiveStepFactor());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().interactiveStepFactor(0.99).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().interactiveStepFactor(Double.POSITIVE_INFINITY).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().mode(null).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().interpolation(null).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().phong(null).build());
        assertThrows(IllegalArgumentException.class, () -> D.toBuilder().window(null).build());
        // a window is two finite values, the first below the second, or AUTO
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(2, 2));
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(3, 2));
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(Double.NaN, 2));
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(2, Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(-1e39, 1));
        // ends up to a float's largest are a window, as long as the width is a float too; past them the frames' floats
        // would be infinite
        assertEquals(Float.MAX_VALUE, new ColourWindow(0.5 * Float.MAX_VALUE, Float.MAX_VALUE).hi());
        assertEquals(-Float.MAX_VALUE, new ColourWindow(-Float.MAX_VALUE, -0.5 * Float.MAX_VALUE).lo());
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(-Float.MAX_VALUE, Float.MAX_VALUE));
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(-3e38, 3e38));
        assertThrows(IllegalArgumentException.class, () -> new ColourWindow(0, Double.POSITIVE_INFINITY));
        assertTrue(ColourWindow.AUTO.automatic());
        assertFalse(new ColourWindow(0, 1).automatic());
    }

    @Test
    void eachSetterChangesOnlyWhatItNamesAndACopyKeepsEveryField() {
        Phong p = new Phong(0.2, 0.5, 0.3, 20);
        RenderSettings s = D.toBuilder().mode(RenderMode.MIP).interpolation(Interpolation.NEAREST).step(0.25).shading(true)
                .phong(p).jitter(0.5).earlyTermination(0.9).interactive(true).jump(4)
                .interactiveStepFactor(2).colourMap(ColourMap.MAGMA).window(new ColourWindow(-1, 2.5)).legend(true).seed(7).slice(new Slice(Slice.Axis.Z, 0.25))
                .isosurfaces(List.of(new Isosurface(3, 1, 0, 0, 0.5))).crop(new CropBox(0, 0.5, 0.1, 1, 0, 1))
                .clip(new ClipPlane(true, 0, 2, 0, 1)).build();
        assertEquals(new RenderSettings(RenderMode.MIP, Interpolation.NEAREST, 0.25, true, p, 0.5, 0.9, true, 4, 2, ColourMap.MAGMA, new ColourWindow(-1, 2.5), true, 7,
                new Slice(Slice.Axis.Z, 0.25), List.of(new Isosurface(3, 1, 0, 0, 0.5)), new CropBox(0, 0.5, 0.1, 1, 0, 1),
                new ClipPlane(true, 0, 1, 0, 1)), s);
        assertEquals(new RenderSettings(RenderMode.COMPOSITE, Interpolation.TRILINEAR, 0, false, Phong.DEFAULT, 0, 0.99, false, 3, 1,
                ColourMap.GREY, ColourWindow.AUTO, false, 1, Slice.CENTRE, List.of(), CropBox.FULL, ClipPlane.NONE), D, "the documented defaults");
        // a builder made from settings that differ from the defaults in every field gives them back whole
        assertEquals(s, s.toBuilder().build());
        assertEquals(D, s.toBuilder().mode(RenderMode.COMPOSITE).interpolation(Interpolation.TRILINEAR).step(0).shading(false)
                .phong(Phong.DEFAULT).jitter(0).earlyTermination(0.99).interactive(false).jump(3).interactiveStepFactor(1)
                .colourMap(ColourMap.GREY).window(ColourWindow.AUTO).legend(false).seed(1).slice(Slice.CENTRE).isosurfaces(List.of()).crop(CropBox.FULL)
                .clip(ClipPlane.NONE).build());
    }

    @Test
    void theGradientIsNeededForTheTwoDModeAndForShadedCompositing() {
        for (RenderMode m : RenderMode.values()) {
            boolean shadable = m == RenderMode.COMPOSITE || m == RenderMode.TF2D;
            // the 2D transfer function reads the gradient, isosurfaces are always lit
            boolean always = m == RenderMode.TF2D || m == RenderMode.ISO;
            assertEquals(always, D.toBuilder().mode(m).build().needsGradient(), m + " unshaded");
            assertEquals(always || shadable, D.toBuilder().mode(m).shading(true).build().needsGradient(), m + " shaded");
            assertEquals(m, RenderMode.fromLabel(m.label().toUpperCase(java.util.Locale.ROOT)));
        }
        assertFalse(RenderMode.SLICER.needsGradient());
        assertTrue(RenderMode.TF2D.needsGradient());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> RenderMode.fromLabel("xray"));
        assertTrue(e.getMessage().contains("'xray'"), e.getMessage());
    }
}
