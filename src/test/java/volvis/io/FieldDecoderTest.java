package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import volvis.volume.MemoryBudget;

/** The voxel count every reader checks before it allocates: nothing is allocated here. */
class FieldDecoderTest {
    private static final Path FILE = Path.of("counted.raw");

    @Test
    void theLargestArrayIsAVolumeAndOneVoxelMoreIsNot() throws FileFormatException {
        long max = MemoryBudget.MAX_ARRAY_LENGTH;
        assertEquals(max, FieldDecoder.voxelCount(FILE, max, 1, 1));
        assertEquals(max, FieldDecoder.voxelCount(FILE, 1, 1, max));
        FileFormatException e = assertThrows(FileFormatException.class, () -> FieldDecoder.voxelCount(FILE, 1, max + 1, 1));
        assertEquals(FILE + ": dims 1 x " + (max + 1) + " x 1 give more voxels than a volume can hold (at most " + max + ")", e.getMessage());
    }

    @Test
    void aProductThatOverflowsALongIsTooManyVoxels() {
        long big = 1L << 32;
        FileFormatException e = assertThrows(FileFormatException.class, () -> FieldDecoder.voxelCount(FILE, big, big, big));
        assertEquals(FILE + ": dims " + big + " x " + big + " x " + big + " give more voxels than a volume can hold (at most "
                + MemoryBudget.MAX_ARRAY_LENGTH + ")", e.getMessage());
    }

    @Test
    void aHeapWithoutOneBlockThatLargeIsSaidWithTheSize() {
        // what allocate says when the free bytes were counted but no block of them is large enough
        volvis.volume.Grid g = volvis.volume.Grid.of(new int[] {1024, 1024, 512}, new double[] {1, 1, 1}, new double[] {0, 0, 0});
        assertEquals(FILE + ": 1024 x 1024 x 512 voxels need 2.0 GB, more than the heap can give in one block (raise -Xmx)",
                FieldDecoder.noContiguousBlock(FILE, g).getMessage());
    }
}
