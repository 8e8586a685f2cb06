package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.List;
import org.junit.jupiter.api.Test;

class FrameBudgetTest {
    @Test
    void raysAreTheTracedPixelsOfAJump() {
        assertEquals(100 * 50, FrameBudget.rays(100, 50, 1));
        // every third pixel from 0: 0, 3, ..., 99 is 34 columns; 0..48 is 17 rows
        assertEquals(34 * 17, FrameBudget.rays(100, 50, 3));
        assertEquals(1, FrameBudget.rays(1, 1, 8));
    }

    @Test
    void beforeAnyFrameTheFirstJumpIsUsed() {
        assertEquals(new FrameBudget.Choice(FrameBudget.FIRST_JUMP, 1), new FrameBudget().choose(500, 500, 33, 1));
    }

    private static FrameBudget.Choice c(int k, double m) {
        return new FrameBudget.Choice(k, m);
    }

    @Test
    void theChoiceIsTheFirstRungOfTheLadderThatFitsTheBudget() {
        FrameBudget b = new FrameBudget();
        // 1000 ns a ray, measured on a 600 x 600 frame at k = 3 (200 x 200 rays = 40 ms): one ray count,
        // so no fixed part
        b.record(600, 600, 3, 40_000_000L);
        // full step: k = 1: 360 ms, k = 2: 90 ms, k = 3: 40 ms, k = 4: 22.5 ms
        assertEquals(c(4, 1), b.choose(600, 600, 33, 1));
        assertEquals(c(3, 1), b.choose(600, 600, 40, 1));
        assertEquals(c(2, 1), b.choose(600, 600, 90, 1));
        assertEquals(c(1, 1), b.choose(600, 600, 400, 1));
        // past k = 4 the step doubles first: (4, x2) 11.25 ms, (5, x2) 7.2 ms, (6, x2) 5 ms, (8, x2) 2.8 ms, (8, x4) 1.4 ms
        assertEquals(c(4, 2), b.choose(600, 600, 12, 1));
        assertEquals(c(5, 2), b.choose(600, 600, 10, 1));
        assertEquals(c(6, 2), b.choose(600, 600, 6, 1));
        assertEquals(c(8, 2), b.choose(600, 600, 3, 1));
        assertEquals(c(8, 4), b.choose(600, 600, 2, 1));
        // a budget nothing meets takes the last rung (with no fixed part, every coarser choice saves time)
        assertEquals(c(FrameBudget.MAX_JUMP, 4), b.choose(600, 600, 0.001, 1));
        // a smaller view needs less
        assertEquals(c(2, 1), b.choose(300, 300, 33, 1));
        // the user's own coarser step halves each ray's cost: k = 3 takes 20 ms
        assertEquals(c(3, 1), b.choose(600, 600, 33, 2));
    }

    @Test
    void framesAtACoarserStepAreCountedAsFewerFullRays() {
        FrameBudget b = new FrameBudget();
        // 150 x 150 rays at twice the step in 11.25 ms: 1000 ns per ray at the full step
        b.record(600, 600, 4, 2, 11_250_000L);
        assertEquals(1000, b.model()[1], 1e-9);
        assertEquals(c(4, 1), b.choose(600, 600, 33, 1));
    }

    @Test
    void aFixedPartIsToldApartOnceTwoRayCountsWereSeen() {
        FrameBudget b = new FrameBudget();
        // each frame costs 20 ms of set-up plus 100 ns a ray
        b.record(600, 600, 3, 20_000_000L + 100L * 200 * 200);
        b.record(600, 600, 6, 20_000_000L + 100L * 100 * 100);
        double[] m = b.model();
        assertEquals(20e6, m[0], 1);
        assertEquals(100, m[1], 1e-6);
        // 33 ms leaves 13 ms for rays: 130000 rays, k = 2 gives 90000
        assertEquals(c(2, 1), b.choose(600, 600, 33, 1));
        // within the set-up time no jump fits; a coarser picture than where rays cost the set-up saves little:
        // 20 ms / 100 ns = 200000 rays, which k = 2 (90000) meets and k = 1 (360000) does not
        assertEquals(c(2, 1), b.choose(600, 600, 10, 1));
    }

    @Test
    void theModelFollowsTheLastFramesOnly() {
        FrameBudget b = new FrameBudget();
        for (int i = 0; i < FrameBudget.HISTORY; i++) {
            b.record(100, 100, 1, 100_000_000L); // 10 us a ray
        }
        for (int i = 0; i < FrameBudget.HISTORY; i++) {
            b.record(100, 100, 1, 1_000_000L); // 0.1 us a ray: the old frames are forgotten
        }
        assertEquals(0, b.model()[0]);
        assertEquals(100, b.model()[1], 1e-9);
        assertEquals(c(1, 1), b.choose(100, 100, 1.5, 1));
    }

    @Test
    void aFitThatNoiseMakesNegativeFallsBackToTimePerRay() {
        FrameBudget b = new FrameBudget();
        // more rays, less time: no meaningful line; the mean time over the mean rays is used
        b.record(100, 100, 1, 1_000_000L);
        b.record(100, 100, 2, 3_000_000L);
        double[] m = b.model();
        assertEquals(0, m[0]);
        assertEquals(2_000_000.0 / ((10000 + 2500) / 2.0), m[1], 1e-9);
    }

    @Test
    void refinementGoesThroughTheStagesFinerThanTheDragsJump() {
        assertEquals(List.of(4, 2), FrameBudget.refinement(8));
        assertEquals(List.of(4, 2), FrameBudget.refinement(5));
        assertEquals(List.of(2), FrameBudget.refinement(4));
        assertEquals(List.of(2), FrameBudget.refinement(3));
        assertEquals(List.of(), FrameBudget.refinement(2));
        assertEquals(List.of(), FrameBudget.refinement(1));
    }

    @Test
    void framesOfAnotherKindStartTheModelAfreshWithoutTheirFirst() {
        FrameBudget b = new FrameBudget();
        // trilinear frames at 1 us a ray
        b.record("trilinear", 600, 600, 3, 1, 40_000L * 1000);
        assertNull(b.model(), "the first frame of a kind sets it up: left out");
        b.record("trilinear", 600, 600, 3, 1, 40_000L * 1000);
        b.record("trilinear", 600, 600, 6, 1, 10_000L * 1000);
        assertEquals(1000, b.model()[1], 1e-6);
        // a cubic filter: its first frame (with the prefilter) is left out and the trilinear ones are forgotten
        b.record("cubic", 600, 600, 3, 1, 2_000_000_000L);
        assertNull(b.model());
        assertEquals(new FrameBudget.Choice(FrameBudget.FIRST_JUMP, 1), b.choose(600, 600, 33, 1));
        b.record("cubic", 600, 600, 3, 1, 40_000L * 5000);
        assertEquals(5000, b.model()[1], 1e-6, "only the cubic frame");
        // the same kind again: the history goes on
        b.record("cubic", 600, 600, 6, 1, 10_000L * 5000);
        assertEquals(5000, b.model()[1], 1e-6);
        assertEquals(0, b.model()[0], 1e-3);
    }
}
