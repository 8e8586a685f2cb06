package volvis.volume;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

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
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> GradientVolume.checkFits(n));
        assertTrue(e.getMessage().contains("too large for a gradient"), e.getMessage());
    }

    @Test
    void aGradientOfMoreBytesThanTheHeapHasFreeIsRefusedAndOneThatFitsIsNot() {
        // six bytes a voxel: a fifth of the free heap in voxels needs more than it, a hundredth fits
        long free = available();
        long n = free / 5;
        assumeTrue(3 * n <= MemoryBudget.MAX_ARRAY_LENGTH, "a heap small enough for the array limit not to come first");
        NotEnoughMemoryException e = assertThrows(NotEnoughMemoryException.class, () -> GradientVolume.checkFits(n));
        assertTrue(e.getMessage().startsWith("the gradient needs "), e.getMessage());
        assertDoesNotThrow(() -> GradientVolume.checkFits(free / 100));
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
                IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> TricubicVolume.checkFits(n[0], n[1], n[2], k));
                assertTrue(e.getMessage().contains("too large for tricubic filtering: 2136719872 voxels"), e.getMessage());
                n[axis] = 1282;
                // 1285 x 1291 x 1291 is within the limit: refused for memory, not for the array
                assertThrows(NotEnoughMemoryException.class, () -> TricubicVolume.checkFits(n[0], n[1], n[2], k));
            }
        }
    }

    @Test
    void tricubicCoefficientsFillingAnArrayExactlyAreNotTooLarge() {
        // 7 x 17 x 18046081 = 2^31 - 9, the array limit itself: refused for memory (8 GB), not for the array
        assertEquals(MemoryBudget.MAX_ARRAY_LENGTH, 7L * 17 * 18046081);
        assertThrows(NotEnoughMemoryException.class, () -> TricubicVolume.checkFits(4, 14, 18046078, CubicKernel.CATMULL_ROM));
    }

    @Test
    void theBSplineNeedsACopyOfTheValuesBesideTheCoefficients() {
        // padded coefficients of about 0.6 of the free heap: they fit alone (Catmull-Rom), not with the
        // B-spline's prefiltered copy of as many values again
        long free = available();
        int n = (int) Math.cbrt(0.6 * free / 4) - 3;
        assumeTrue((long) (n + 3) * (n + 3) * (n + 3) <= MemoryBudget.MAX_ARRAY_LENGTH, "within the array limit");
        assertDoesNotThrow(() -> TricubicVolume.checkFits(n, n, n, CubicKernel.CATMULL_ROM));
        NotEnoughMemoryException e = assertThrows(NotEnoughMemoryException.class, () -> TricubicVolume.checkFits(n, n, n, CubicKernel.B_SPLINE));
        assertTrue(e.getMessage().startsWith("tricubic filtering needs "), e.getMessage());
    }
}
