package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The settings' edges (each limit itself accepted, one past it refused), copies and the modes' names. */
class RenderSettingsTest {
    private static final RenderSettings D = RenderSettings.defaults();

    @Test
    void eachLimitIsAcceptedAndOnePastItRefused() {
        assertEquals(0, D.withStep(0).step(), "0: the default step");
        assertThrows(IllegalArgumentException.class, () -> D.withStep(-1e-9));
        assertThrows(IllegalArgumentException.class, () -> D.withStep(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> D.withStep(Double.POSITIVE_INFINITY));
        assertEquals(0, D.withJitter(0).jitter());
        assertEquals(1, D.withJitter(1).jitter());
        assertThrows(IllegalArgumentException.class, () -> D.withJitter(-0.01));
        assertThrows(IllegalArgumentException.class, () -> D.withJitter(1.01));
        assertEquals(1, D.withEarlyTermination(1).earlyTermination());
        assertThrows(IllegalArgumentException.class, () -> D.withEarlyTermination(0));
        assertThrows(IllegalArgumentException.class, () -> D.withEarlyTermination(1.01));
        assertEquals(1, D.withJump(1).jump());
        assertThrows(IllegalArgumentException.class, () -> D.withJump(0));
        assertEquals(1, D.withInteractiveStepFactor(1).interactiveStepFactor());
        assertThrows(IllegalArgumentException.class, () -> D.withInteractiveStepFactor(0.99));
        assertThrows(IllegalArgumentException.class, () -> D.withInteractiveStepFactor(Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> D.withMode(null));
        assertThrows(IllegalArgumentException.class, () -> D.withInterpolation(null));
        assertThrows(IllegalArgumentException.class, () -> D.withPhong(null));
    }

    @Test
    void eachCopyChangesOnlyWhatItNames() {
        Phong p = new Phong(0.2, 0.5, 0.3, 20);
        RenderSettings s = D.withMode(RenderMode.MIP).withInterpolation(Interpolation.NEAREST).withStep(0.25).withShading(true)
                .withPhong(p).withJitter(0.5).withEarlyTermination(0.9).withInteractive(true).withJump(4)
                .withInteractiveStepFactor(2).withColourSlicerAndMip(true).withSlice(new Slice(Slice.Axis.Z, 0.25));
        assertEquals(new RenderSettings(RenderMode.MIP, Interpolation.NEAREST, 0.25, true, p, 0.5, 0.9, true, 4, 2, true, D.seed(),
                new Slice(Slice.Axis.Z, 0.25)), s);
        assertEquals(new RenderSettings(RenderMode.COMPOSITE, Interpolation.TRILINEAR, 0, false, Phong.DEFAULT, 0, 0.99, false, 3, 1,
                false, 1, Slice.CENTRE), D, "the documented defaults");
    }

    @Test
    void theGradientIsNeededForTheTwoDModeAndForShadedCompositing() {
        for (RenderMode m : RenderMode.values()) {
            boolean shadable = m == RenderMode.COMPOSITE || m == RenderMode.TF2D;
            assertEquals(m == RenderMode.TF2D, D.withMode(m).needsGradient(), m + " unshaded");
            assertEquals(m == RenderMode.TF2D || shadable, D.withMode(m).withShading(true).needsGradient(), m + " shaded");
            assertEquals(m, RenderMode.fromLabel(m.label().toUpperCase(java.util.Locale.ROOT)));
        }
        assertFalse(RenderMode.SLICER.needsGradient());
        assertTrue(RenderMode.TF2D.needsGradient());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> RenderMode.fromLabel("xray"));
        assertTrue(e.getMessage().contains("'xray'"), e.getMessage());
    }
}
