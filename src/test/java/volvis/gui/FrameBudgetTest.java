package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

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
        assertEquals(FrameBudget.FIRST_JUMP, new FrameBudget().jump(500, 500, 33));
    }

    @Test
    void theJumpIsTheFinestWhoseRaysFitTheBudget() {
        FrameBudget b = new FrameBudget();
        // 1000 ns a ray, measured on a 600 x 600 frame at k = 3 (200 x 200 rays = 40 ms): one ray count,
        // so no fixed part
        b.record(600, 600, 3, 40_000_000L);
        // k = 1: 360 ms, k = 2: 90 ms, k = 3: 40 ms, k = 4: 22.5 ms, k = 6: 10 ms
        assertEquals(4, b.jump(600, 600, 33));
        assertEquals(3, b.jump(600, 600, 40));
        assertEquals(2, b.jump(600, 600, 90));
        assertEquals(1, b.jump(600, 600, 400));
        assertEquals(6, b.jump(600, 600, 10));
        // a budget no jump meets takes the coarsest (with no fixed part, every coarser k saves time)
        assertEquals(FrameBudget.MAX_JUMP, b.jump(600, 600, 0.001));
        // a smaller view needs less
        assertEquals(2, b.jump(300, 300, 33));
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
        assertEquals(2, b.jump(600, 600, 33));
        // within the set-up time no jump fits; a coarser picture than where rays cost the set-up saves little:
        // 20 ms / 100 ns = 200000 rays, which k = 2 (90000) meets and k = 1 (360000) does not
        assertEquals(2, b.jump(600, 600, 10));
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
        assertEquals(1, b.jump(100, 100, 1.5));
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
}
