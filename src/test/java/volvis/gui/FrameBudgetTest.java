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
        // 1000 ns a ray, measured on a 600 x 600 frame at k = 3 (200 x 200 rays = 40 ms)
        b.record(600, 600, 3, 40_000_000L);
        // k = 1: 360 ms, k = 2: 90 ms, k = 3: 40 ms, k = 4: 22.5 ms, k = 6: 10 ms
        assertEquals(4, b.jump(600, 600, 33));
        assertEquals(3, b.jump(600, 600, 40));
        assertEquals(2, b.jump(600, 600, 90));
        assertEquals(1, b.jump(600, 600, 400));
        assertEquals(6, b.jump(600, 600, 10));
        // a budget no jump meets takes the coarsest
        assertEquals(FrameBudget.MAX_JUMP, b.jump(600, 600, 0.001));
        // a smaller view needs less
        assertEquals(2, b.jump(300, 300, 33));
    }

    @Test
    void theCostFollowsTheLastFramesHalfwayAtATime() {
        FrameBudget b = new FrameBudget();
        b.record(100, 100, 1, 10_000_000L); // 1000 ns a ray
        b.record(100, 100, 1, 30_000_000L); // 3000: the estimate is 2000
        // 2000 ns x 10000 rays = 20 ms at k = 1; a budget of 19 ms needs k = 2 (2500 rays, 5 ms)
        assertEquals(1, b.jump(100, 100, 20));
        assertEquals(2, b.jump(100, 100, 19.9));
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
