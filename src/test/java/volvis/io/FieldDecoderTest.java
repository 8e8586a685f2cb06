package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.SequenceInputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;
import volvis.volume.MemoryBudget;

/** The voxel count every reader checks before it allocates (nothing is allocated there), and what a field's read consumes. */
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

    /** The field's samples, little-endian floats, then a stream that fails: the bytes after the field are damaged. */
    private static InputStream fieldThenDamage(float[] samples) {
        ByteBuffer b = ByteBuffer.allocate(4 * samples.length).order(ByteOrder.LITTLE_ENDIAN);
        for (float v : samples) {
            b.putFloat(v);
        }
        InputStream damaged = new InputStream() {
            @Override
            public int read() throws IOException {
                throw new IOException("read past the field");
            }

            @Override
            public int read(byte[] b, int off, int len) throws IOException {
                throw new IOException("read past the field");
            }
        };
        return new SequenceInputStream(new ByteArrayInputStream(b.array()), damaged);
    }

    @Test
    void aComponentOrTheMagnitudeIsReadWithoutTouchingTheBytesAfterTheField() throws IOException {
        // fewer tuples than one magnitude chunk (2^16), and one chunk and 8 more
        for (int[] dims : new int[][] {{2, 2, 2}, {16, 64, 64}, {2, 2, 16386}}) {
            volvis.volume.Grid g = volvis.volume.Grid.of(dims, new double[] {1, 1, 1}, new double[] {0, 0, 0});
            int n = dims[0] * dims[1] * dims[2];
            float[] samples = new float[3 * n];
            for (int i = 0; i < n; i++) {
                samples[3 * i] = 3 * i;
                samples[3 * i + 1] = 4 * i;
                samples[3 * i + 2] = 12 * i;
            }
            float[] y = FieldDecoder.read(FILE, g, new FieldInfo("v:1", DataType.FLOAT, "v", 1, 3), DataType.FLOAT,
                    ByteOrder.LITTLE_ENDIAN, fieldThenDamage(samples), LoadProgress.NONE).values();
            float[] m = FieldDecoder.read(FILE, g, new FieldInfo("v:magnitude", DataType.FLOAT, "v", FieldInfo.MAGNITUDE, 3),
                    DataType.FLOAT, ByteOrder.LITTLE_ENDIAN, fieldThenDamage(samples), LoadProgress.NONE).values();
            for (int i = 0; i < n; i++) {
                assertEquals(4f * i, y[i]);
                assertEquals(13f * i, m[i], 1e-6f * i, "tuple " + i + " of " + n);
            }
        }
    }
}
