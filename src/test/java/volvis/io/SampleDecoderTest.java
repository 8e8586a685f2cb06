package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.ReadableByteChannel;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import volvis.volume.DataType;

/**
 * The decoder every reader's raw data goes through: each type in both byte orders, from channels that
 * hand out their bytes in pieces of any size (one byte, none at times), interleaved components, the
 * bytes it reads (never more than the samples need), its progress and its cancellation.
 */
class SampleDecoderTest {

    /** A channel over {@code data} that gives at most {@code piece} bytes a read, and 0 bytes every {@code stall}-th read. */
    private static final class Trickle implements ReadableByteChannel {
        private final byte[] data;
        private final int piece;
        private final int stall;
        private int at;
        private int reads;

        Trickle(byte[] data, int piece, int stall) {
            this.data = data;
            this.piece = piece;
            this.stall = stall;
        }

        @Override
        public int read(ByteBuffer dst) {
            reads++;
            if (at == data.length) {
                return -1;
            }
            if (stall > 0 && reads % stall == 0) {
                return 0;
            }
            int n = Math.min(Math.min(piece, dst.remaining()), data.length - at);
            dst.put(data, at, n);
            at += n;
            return n;
        }

        @Override
        public boolean isOpen() {
            return true;
        }

        @Override
        public void close() {
        }
    }

    /** Values of each type that its conversion to float keeps exactly, including each type's extremes. */
    private static double[] valuesOf(DataType t) {
        return switch (t) {
            case BYTE -> new double[] {0, 1, 127, 128, 255};
            case CHAR -> new double[] {-128, -1, 0, 1, 127};
            case SHORT -> new double[] {-32768, -1, 0, 1, 32767};
            case USHORT -> new double[] {0, 1, 32767, 32768, 65535};
            case INT -> new double[] {-2147483648.0, -65536, -1, 0, 1 << 30};
            case UINT -> new double[] {0, 1, 2147483648.0, 4294967040.0, 65536};
            case LONG -> new double[] {-0x1p63, -1, 0, 1L << 40, 0x1p62};
            case ULONG -> new double[] {0, 1, 0x1p63, 0x1p64 - 0x1p40, 1L << 40};
            case FLOAT -> new double[] {-1.5, 0, 0.25, 3.4028234663852886E38, Float.MIN_VALUE};
            case DOUBLE -> new double[] {-1.5, 0, 0.25, 1e30, -2e-3};
        };
    }

    /** The values as samples of {@code t} in {@code order}, written with ByteBuffer's own puts. */
    private static byte[] encode(DataType t, ByteOrder order, double[] values) {
        ByteBuffer b = ByteBuffer.allocate(values.length * t.bytesPerSample()).order(order);
        for (double v : values) {
            switch (t) {
                case BYTE, CHAR -> b.put((byte) (long) v);
                case SHORT, USHORT -> b.putShort((short) (long) v);
                case INT, UINT -> b.putInt((int) (long) v);
                case LONG -> b.putLong((long) v);
                case ULONG -> b.putLong(new java.math.BigDecimal(v).toBigInteger().longValue());
                case FLOAT -> b.putFloat((float) v);
                case DOUBLE -> b.putDouble(v);
            }
        }
        return b.array();
    }

    private static float[] asFloats(double[] v) {
        float[] f = new float[v.length];
        for (int i = 0; i < v.length; i++) {
            f[i] = (float) v[i];
        }
        return f;
    }

    @Test
    void everyTypeInEitherOrderFromPiecesOfAnySize() throws IOException {
        for (DataType t : DataType.values()) {
            for (ByteOrder order : new ByteOrder[] {ByteOrder.BIG_ENDIAN, ByteOrder.LITTLE_ENDIAN}) {
                double[] v = valuesOf(t);
                byte[] bytes = encode(t, order, v);
                for (int piece : new int[] {1, 3, bytes.length}) {
                    float[] dest = new float[v.length];
                    long read = SampleDecoder.decode(new Trickle(bytes, piece, 3), t, order, dest, LoadProgress.NONE);
                    String what = t + " " + order + " in pieces of " + piece;
                    assertEquals(bytes.length, read, what);
                    assertArrayEquals(asFloats(v), dest, what);
                }
            }
        }
    }

    @Test
    void theStreamFormReturnsTheBytesRead() throws IOException {
        byte[] bytes = encode(DataType.SHORT, ByteOrder.BIG_ENDIAN, new double[] {-7, 300, 2});
        float[] dest = new float[3];
        long read = SampleDecoder.decode(new ByteArrayInputStream(bytes), DataType.SHORT, ByteOrder.BIG_ENDIAN, dest,
                LoadProgress.NONE);
        assertEquals(6, read);
        assertArrayEquals(new float[] {-7, 300, 2}, dest);
    }

    @Test
    void readsNoByteBeyondTheSamples() throws IOException {
        // the channel holds two more samples than asked for: they stay in it for whoever reads next
        byte[] bytes = encode(DataType.USHORT, ByteOrder.LITTLE_ENDIAN, new double[] {1, 2, 3, 4, 5});
        for (int piece : new int[] {1, 4, 10}) {
            Trickle in = new Trickle(bytes, piece, 0);
            float[] dest = new float[3];
            assertEquals(6, SampleDecoder.decode(in, DataType.USHORT, ByteOrder.LITTLE_ENDIAN, dest, LoadProgress.NONE));
            assertArrayEquals(new float[] {1, 2, 3}, dest);
            assertEquals(6, in.at, "pieces of " + piece);
        }
    }

    @Test
    void aChannelEndingEarlyGivesTheBytesItHadAndTheWholeSamplesInThem() throws IOException {
        byte[] bytes = encode(DataType.INT, ByteOrder.BIG_ENDIAN, new double[] {10, 20, 30});
        byte[] cut = java.util.Arrays.copyOf(bytes, 10); // two samples and half of the third
        float[] dest = {-1, -1, -1, -1};
        long read = SampleDecoder.decode(new Trickle(cut, 3, 2), DataType.INT, ByteOrder.BIG_ENDIAN, dest, LoadProgress.NONE);
        assertEquals(10, read);
        assertArrayEquals(new float[] {10, 20, -1, -1}, dest);
    }

    @Test
    void keepsOneComponentOfInterleavedVectors() throws IOException {
        // 3 components of 2 bytes: the group (6 bytes) does not divide the decoder's chunk, so groups cross
        // the chunks' ends; enough vectors for several chunks
        int n = 400_000;
        double[] all = new double[3 * n];
        for (int i = 0; i < n; i++) {
            all[3 * i] = i % 30000;
            all[3 * i + 1] = -(i % 20000);
            all[3 * i + 2] = i % 7;
        }
        byte[] bytes = encode(DataType.SHORT, ByteOrder.BIG_ENDIAN, all);
        for (int first = 0; first < 3; first++) {
            float[] dest = new float[n];
            List<Double> progress = new ArrayList<>();
            long read = SampleDecoder.decode(new Trickle(bytes, 100_003, 5), DataType.SHORT, ByteOrder.BIG_ENDIAN, dest,
                    first, 3, progress::add);
            assertEquals(bytes.length, read);
            for (int i = 0; i < n; i++) {
                if (dest[i] != (float) all[3 * i + first]) {
                    throw new AssertionError("component " + first + " of vector " + i + ": " + dest[i]);
                }
            }
            assertTrue(progress.size() > 2, "progress reported along the way");
            for (int i = 1; i < progress.size(); i++) {
                assertTrue(progress.get(i) >= progress.get(i - 1), "progress never goes back");
            }
            assertEquals(1.0, progress.get(progress.size() - 1), 0.0);
            assertTrue(progress.get(0) < 0.5, "the first report comes early: " + progress.get(0));
        }
    }

    @Test
    void convertTakesOnlyWholeGroupsAndLeavesTheRest() {
        ByteBuffer buf = ByteBuffer.wrap(encode(DataType.SHORT, ByteOrder.BIG_ENDIAN, new double[] {1, 2, 3, 4, 5}));
        float[] dest = new float[4];
        // groups of two components, keep the second: (1, 2) (3, 4) and the 5 of a group not yet whole
        int next = SampleDecoder.convert(buf, DataType.SHORT, dest, 1, 1, 2);
        assertEquals(3, next);
        assertArrayEquals(new float[] {0, 2, 4, 0}, dest);
        assertEquals(2, buf.remaining(), "the half group stays in the buffer");
        // a destination that is full stops the conversion even with whole groups left
        ByteBuffer more = ByteBuffer.wrap(encode(DataType.BYTE, ByteOrder.BIG_ENDIAN, new double[] {9, 8, 7, 6}));
        float[] two = new float[2];
        assertEquals(2, SampleDecoder.convert(more, DataType.BYTE, two, 1, 0, 2));
        assertArrayEquals(new float[] {0, 9}, two);
        assertEquals(2, more.remaining());
        // a buffer ending with a whole group converts it too
        ByteBuffer exact = ByteBuffer.wrap(encode(DataType.SHORT, ByteOrder.BIG_ENDIAN, new double[] {1, 2, 3, 4}));
        float[] e = new float[2];
        assertEquals(2, SampleDecoder.convert(exact, DataType.SHORT, e, 0, 1, 2));
        assertArrayEquals(new float[] {2, 4}, e);
        assertEquals(0, exact.remaining());
        // contiguous samples likewise, into what is left of the destination after index 1
        ByteBuffer flat = ByteBuffer.wrap(encode(DataType.FLOAT, ByteOrder.BIG_ENDIAN, new double[] {0.5, 1.5, 2.5}));
        float[] f = new float[3];
        assertEquals(3, SampleDecoder.convert(flat, DataType.FLOAT, f, 1, 0, 1));
        assertArrayEquals(new float[] {0, 0.5f, 1.5f}, f);
        assertEquals(4, flat.remaining());
    }

    @Test
    void anInterruptedThreadStopsTheDecodeAsACancelledLoad() {
        byte[] bytes = new byte[64];
        Thread.currentThread().interrupt();
        try {
            assertThrows(InterruptedIOException.class, () -> SampleDecoder.decode(new Trickle(bytes, 8, 0), DataType.BYTE,
                    ByteOrder.BIG_ENDIAN, new float[64], LoadProgress.NONE));
        } finally {
            Thread.interrupted();
        }
    }
}
