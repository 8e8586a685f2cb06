package volvis.tf;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The renderer's value-only test before a sample's gradient: never false where the classification could be non-zero. */
class TransferFunction2DReachTest {
    @Test
    void aSampleRuledOutIsTransparentAtEveryGradientUpToTheBound() {
        Random rnd = new Random(4);
        float[] rgba = new float[4];
        int ruledOut = 0;
        int reached = 0;
        for (int t = 0; t < 300; t++) {
            List<TriangleWidget> ws = new ArrayList<>();
            int n = 1 + rnd.nextInt(3);
            for (int i = 0; i < n; i++) {
                ws.add(new TriangleWidget(rnd.nextDouble() * 1000, 0.01 + rnd.nextDouble() * 5, i == 2 ? 0 : rnd.nextDouble(),
                        rnd.nextDouble(), rnd.nextDouble(), rnd.nextDouble()));
            }
            TransferFunction2D.Packed p = new TransferFunction2D(ws).pack();
            for (int k = 0; k < 200; k++) {
                float f = (float) (rnd.nextDouble() * 1200 - 100);
                float bound = (float) (rnd.nextDouble() * 200);
                if (p.mayReach(f, bound)) {
                    reached++;
                    continue;
                }
                ruledOut++;
                for (float gm : new float[] {0, bound, Math.nextDown(bound), bound * rnd.nextFloat(), bound * 0.5f}) {
                    assertEquals(0f, p.classify(f, gm, rgba), "ruled out at " + f + " with bound " + bound + " but visible at |grad| " + gm);
                }
            }
        }
        assertTrue(ruledOut > 1000 && reached > 1000, ruledOut + " ruled out, " + reached + " reached");
    }

    @Test
    void theBandIsTheRadiusTimesTheBoundOnEitherSideAndTransparentWidgetsReachNothing() {
        TransferFunction2D.Packed p = new TransferFunction2D(List.of(new TriangleWidget(100, 2, 0.5, 1, 1, 1))).pack();
        assertTrue(p.mayReach(100, 0), "at the base, even with no gradient");
        assertTrue(p.mayReach(120, 10), "the band's edge: |100 - 120| = 2 x 10");
        assertTrue(p.mayReach(80, 10));
        assertFalse(p.mayReach(120.01f, 10), "just past it");
        assertFalse(p.mayReach(79.99f, 10));
        assertTrue(p.classify(119.9f, 10, new float[4]) > 0, "inside the band a widget is visible at the bound");
        TransferFunction2D.Packed clear = new TransferFunction2D(List.of(new TriangleWidget(100, 2, 0, 1, 1, 1))).pack();
        assertFalse(clear.mayReach(100, 10), "a widget of opacity 0 gives nothing");
        assertFalse(new TransferFunction2D(List.of()).pack().mayReach(0, 1e9f), "no widgets");
    }
}
