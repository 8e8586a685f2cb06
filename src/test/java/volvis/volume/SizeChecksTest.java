package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

/**
 * The checks that refuse a gradient or a tricubic reconstruction before allocating it, at sizes chosen from
 * this JVM's heap: they allocate nothing, so sizes of gigabytes cost nothing to test.
 */
class SizeChecksTest {
    private static long available() {
        System.gc();
        return MemoryBudget.available();
    }

    @Test
    void aGradientOfMoreComponentsThanAnArrayHoldsIsTooLarge() {
        long n = MemoryBudget.MAX_ARRAY_LENGTH / 3 + 1;
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> GradientVolume.checkFits(n, MemoryBudget::refusal));
        assertTrue(e.getMessage().contains("too large for a gradient"), e.getMessage());
    }

    @Test
    void aGradientOfMoreBytesThanTheHeapHasFreeIsRefusedAndOneThatFitsIsNot() {
        // six bytes a voxel: a fifth of the free heap in voxels needs more than it, a hundredth fits
        long free = available();
        long n = free / 5;
        assumeTrue(3 * n <= MemoryBudget.MAX_ARRAY_LENGTH, "a heap small enough for the array limit not to come first");
        NotEnoughMemoryException e = assertThrows(NotEnoughMemoryException.class, () -> GradientVolume.checkFits(n, MemoryBudget::refusal));
        assertTrue(e.getMessage().startsWith("the gradient needs "), e.getMessage());
        assertDoesNotThrow(() -> GradientVolume.checkFits(free / 100, MemoryBudget::refusal));
    }

    @Test
    void aGradientTheHeapCannotGiveInOneBlockSaysHowManyBytesItNeeds() {
        // six bytes a voxel: 2^20 voxels need 6 MB
        assertEquals("the gradient needs " + String.format("%.1f MB", 6.0) + ", more than the heap can give in one block (raise -Xmx)",
                GradientVolume.noContiguousBlock(1L << 20).getMessage());
    }

    @Test
    void tricubicCoefficientsPaddedPastAnArrayAreTooLarge() {
        // (1288 + 3)^3 = 2.15e9 padded floats, past the array limit; 1285 x 1291^2 would be within it
        for (CubicKernel k : CubicKernel.values()) {
            for (int axis = 0; axis < 3; axis++) {
                int[] n = {1288, 1288, 1288};
                IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> TricubicVolume.checkFits(n[0], n[1], n[2], k, MemoryBudget::refusal));
                assertTrue(e.getMessage().contains("too large for tricubic filtering: 2136719872 voxels"), e.getMessage());
                n[axis] = 1282;
                // 1285 x 1291 x 1291 is within the limit: refused for memory, not for the array
                assertThrows(NotEnoughMemoryException.class, () -> TricubicVolume.checkFits(n[0], n[1], n[2], k, MemoryBudget::refusal));
            }
        }
    }

    @Test
    void tricubicCoefficientsFillingAnArrayExactlyAreNotTooLarge() {
        // 7 x 17 x 18046081 = 2^31 - 9, the array limit itself: refused for memory (8 GB), not for the array
        assertEquals(MemoryBudget.MAX_ARRAY_LENGTH, 7L * 17 * 18046081);
        assertThrows(NotEnoughMemoryException.class, () -> TricubicVolume.checkFits(4, 14, 18046078, CubicKernel.CATMULL_ROM, MemoryBudget::refusal));
    }

    @Test
    void theBSplineNeedsACopyOfTheValuesBesideTheCoefficients() {
        // padded coefficients of about 0.6 of the free heap: they fit alone (Catmull-Rom), not with the
        // B-spline's prefiltered copy of as many values again
        long free = available();
        int n = (int) Math.cbrt(0.6 * free / 4) - 3;
        assumeTrue((long) (n + 3) * (n + 3) * (n + 3) <= MemoryBudget.MAX_ARRAY_LENGTH, "within the array limit");
        assertDoesNotThrow(() -> TricubicVolume.checkFits(n, n, n, CubicKernel.CATMULL_ROM, MemoryBudget::refusal));
        NotEnoughMemoryException e = assertThrows(NotEnoughMemoryException.class, () -> TricubicVolume.checkFits(n, n, n, CubicKernel.B_SPLINE, MemoryBudget::refusal));
        assertTrue(e.getMessage().startsWith("tricubic filtering needs "), e.getMessage());
    }

    private static Volume small() {
        int[] dims = {5, 4, 3};
        float[] v = new float[60];
        for (int i = 0; i < v.length; i++) {
            v[i] = i * 0.5f; // 0.5 a voxel on x, 2.5 on y, 10 on z
        }
        return new Volume("small", DataType.FLOAT, dims, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    @Test
    void theGradientAsksTheBudgetForSixBytesAVoxelBeforeAnyWork() {
        List<Long> asked = new ArrayList<>();
        AtomicInteger progress = new AtomicInteger();
        NotEnoughMemoryException e = assertThrows(NotEnoughMemoryException.class,
                () -> GradientVolume.of(small(), f -> progress.incrementAndGet(), bytes -> {
                    asked.add(bytes);
                    return "needs what the test refuses";
                }));
        assertEquals("the gradient needs what the test refuses", e.getMessage());
        assertEquals(List.of(6L * 60), asked);
        assertEquals(0, progress.get(), "refused before the first slice");
        // a budget that has room: the same call computes the gradient
        // a budget that has room: the same call computes the gradient (of a linear field: 0.5, 2.5, 10 a voxel)
        assertEquals(Math.sqrt(0.25 + 6.25 + 100), GradientVolume.of(small(), null, bytes -> null).maxMagnitude(), 1e-3);
    }

    @Test
    void tricubicCoefficientsAskTheBudgetForThePaddedFloatsAndTheBSplineCopy() {
        for (CubicKernel k : CubicKernel.values()) {
            List<Long> asked = new ArrayList<>();
            NotEnoughMemoryException e = assertThrows(NotEnoughMemoryException.class,
                    () -> TricubicVolume.of(small(), k, bytes -> {
                        asked.add(bytes);
                        return "needs what the test refuses";
                    }));
            assertEquals("tricubic filtering needs what the test refuses", e.getMessage());
            // (5 + 3) x (4 + 3) x (3 + 3) padded floats, and for the B-spline the 60 values again
            long padded = 4L * 8 * 7 * 6;
            assertEquals(List.of(k == CubicKernel.B_SPLINE ? padded + 4 * 60 : padded), asked, k.name());
            assertNotNull(TricubicVolume.of(small(), k, bytes -> null));
        }
    }
}
