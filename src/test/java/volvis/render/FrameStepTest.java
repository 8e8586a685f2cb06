package volvis.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import volvis.tf.TransferFunction;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** The sample step a frame takes, the bound on samples per ray, and the 2D function's step-corrected opacity. */
class FrameStepTest {
    private static Volume box(double sx, double sy, double sz) {
        return new Volume("box", DataType.FLOAT, new int[] {4, 4, 4}, new double[] {sx, sy, sz}, new double[] {0, 0, 0}, new float[64]);
    }

    private static Frame frame(Volume v, RenderSettings s) {
        Scene scene = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 1), false);
        return new Frame(scene, Camera.resetFor(v, 0, 0, 1), s, 8, 8);
    }

    @Test
    void theDefaultStepIsHalfTheSmallestSpacingAndInteractiveFramesMultiplyIt() {
        Volume v = box(2, 3, 4);
        assertEquals(1.0, frame(v, RenderSettings.builder().build()).step, 0, "half of 2");
        assertEquals(0.7, frame(v, RenderSettings.builder().step(0.7).build()).step, 0);
        assertEquals(3.0, frame(v, RenderSettings.builder().interactive(true).interactiveStepFactor(3).build()).step, 0);
        assertEquals(1.4, frame(v, RenderSettings.builder().step(0.7).interactive(true).interactiveStepFactor(2).build()).step, 1e-15);
        assertEquals(0.7, frame(v, RenderSettings.builder().step(0.7).interactive(false).interactiveStepFactor(2).build()).step, 0,
                "the factor applies to interactive frames only");
    }

    @Test
    void aRayMayTakeExactlyTheMostSamplesAndNoMore() {
        // two voxels 99999 units apart: a step of 1 takes 99999 + 1 = 100000 samples, the most allowed
        Volume v = new Volume("long", DataType.FLOAT, new int[] {2, 1, 1}, new double[] {99_999, 1, 1}, new double[] {0, 0, 0}, new float[2]);
        assertEquals(100_000, Frame.MAX_SAMPLES_PER_RAY);
        Frame.checkStep(v, 1);
        assertThrows(IllegalArgumentException.class, () -> Frame.checkStep(v, 0.99999));
    }

    @Test
    void theCorrectedOpacityFollowsTheClosedFormBetweenTableEntries() {
        // alpha per unit distance a over a step of s units: 1 - (1 - a)^s
        Volume v = box(1, 1, 1);
        Frame f = frame(v, RenderSettings.builder().step(0.37).build());
        double s = 0.37 / RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 1), false).opacityUnit();
        for (int k = 0; k < 200; k++) {
            float a = (float) ((k + 0.37) / 201.0);
            assertEquals(1 - Math.pow(1 - a, s), f.correctOpacity(a), 1e-5, "alpha " + a);
        }
        assertEquals(0, f.correctOpacity(0), 0);
    }

    /**
     * Up to an opacity of 1, for steps below and above the unit: within 1e-4 of the closed form. (The table's chords
     * were off by 0.54 in its last interval for a twentieth of a unit, where the curve rises with an infinite slope, and
     * by 1.9e-3 in the next; the top intervals are computed.)
     */
    @Test
    void theCorrectedOpacityFollowsTheClosedFormUpToOne() {
        Volume v = box(1, 1, 1);
        double unit = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 1), false).opacityUnit();
        for (double step : new double[] {0.05, 0.25, 0.5, 1, 2}) {
            Frame f = frame(v, RenderSettings.builder().step(step * unit).build());
            double worst = 0;
            for (int k = 0; k <= 100_000; k++) {
                float a = (float) (0.99 + 0.01 * k / 100_000.0);
                worst = Math.max(worst, Math.abs(1 - Math.pow(1 - (double) a, step) - f.correctOpacity(a)));
            }
            assertTrue(worst < 1e-4, "a step of " + step + " units: off by up to " + worst);
            assertEquals(1, f.correctOpacity(1), 0, "opaque stays opaque");
        }
    }

    @Test
    void opacitiesAreCorrectedForTheStepInOpacityUnits() {
        // the same step of 0.5 world units through a scene whose opacity unit is 2: a quarter of a unit
        Volume v = box(1, 1, 1);
        Scene base = RenderTestSupport.scene(v, TransferFunction.greyRamp(0, 1), false);
        Scene scene = new Scene(v, null, base.transferFunction(), base.transferFunction2D(), 2);
        Frame f = new Frame(scene, Camera.resetFor(v, 0, 0, 1), RenderSettings.builder().step(0.5).build(), 8, 8);
        for (double a : new double[] {0.1, 0.5, 0.9}) {
            assertEquals(1 - Math.pow(1 - a, 0.25), f.correctOpacity((float) a), 1e-5, "alpha " + a);
        }
    }
}
