package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.zip.Deflater;
import org.junit.jupiter.api.Test;

/**
 * The header checks of one VTK binary array at each of their limits: the last accepted value opens,
 * the first refused one names the file and what is wrong. (The readers' tests and the fuzzing go
 * through real files; these pin each bound, which a file rarely sits on.)
 */
class BlockStreamTest {
    private static final Path FILE = Path.of("a.vti");
    private static final long MAX_BLOCK = 1L << 28;

    /** Header words then {@code payload}, in {@code order}, {@code word} bytes a word. */
    private static byte[] bytes(int word, ByteOrder order, long[] header, byte[] payload) {
        ByteBuffer b = ByteBuffer.allocate(header.length * word + payload.length).order(order);
        for (long h : header) {
            if (word == 8) {
                b.putLong(h);
            } else {
                b.putInt((int) h);
            }
        }
        b.put(payload);
        return b.array();
    }

    private static InputStream open(BlockStream.Compressor c, int word, byte[] data, long needed, long available) throws IOException {
        return BlockStream.open(FILE, "v", new ByteArrayInputStream(data), c, word, ByteOrder.LITTLE_ENDIAN, needed, available);
    }

    private static String refusal(BlockStream.Compressor c, int word, byte[] data, long needed, long available) {
        FileFormatException e = assertThrows(FileFormatException.class, () -> open(c, word, data, needed, available));
        assertTrue(e.getMessage().startsWith(FILE + ": "), e.getMessage());
        return e.getMessage();
    }

    @Test
    void anUncompressedArrayNeedsItsExtentsBytesAndTheFileMustHoldThem() throws IOException {
        byte[] payload = {1, 2, 3, 4, 5, 6, 7, 8};
        for (int word : new int[] {4, 8}) {
            byte[] data = bytes(word, ByteOrder.LITTLE_ENDIAN, new long[] {8}, payload);
            // exactly as many bytes as the extent needs, exactly as many as the file has left
            try (InputStream in = open(BlockStream.Compressor.NONE, word, data, 8, word + 8)) {
                assertArrayEquals(payload, in.readAllBytes());
            }
            // the length is unknown: no check against it
            open(BlockStream.Compressor.NONE, word, data, 8, -1).close();
            assertTrue(refusal(BlockStream.Compressor.NONE, word, data, 9, -1)
                    .endsWith("array 'v' holds 8 bytes, shorter than the 9 its extent needs"));
            assertTrue(refusal(BlockStream.Compressor.NONE, word, data, 8, word + 7)
                    .endsWith("truncated data: array 'v' needs 8 bytes, the file has 7 left"));
        }
        // a header cut short
        assertTrue(refusal(BlockStream.Compressor.NONE, 8, new byte[] {1, 2, 3}, 0, -1)
                .endsWith("truncated data: the header of array 'v' ends early"));
    }

    @Test
    void headerWordsAreReadInTheFilesByteOrderAndUInt32IsUnsigned() throws IOException {
        byte[] payload = new byte[3];
        byte[] big = bytes(4, ByteOrder.BIG_ENDIAN, new long[] {3}, payload);
        try (InputStream in = BlockStream.open(FILE, "v", new ByteArrayInputStream(big), BlockStream.Compressor.NONE, 4,
                ByteOrder.BIG_ENDIAN, 3, -1)) {
            assertEquals(3, in.readAllBytes().length);
        }
        // 0xFFFFFFFF as UInt32 is 4294967295, not -1: short of nothing, but more than the file holds
        byte[] huge = bytes(4, ByteOrder.LITTLE_ENDIAN, new long[] {0xFFFFFFFFL}, payload);
        assertTrue(refusal(BlockStream.Compressor.NONE, 4, huge, 4294967295L, 7)
                .endsWith("truncated data: array 'v' needs 4294967295 bytes, the file has 3 left"));
    }

    private static byte[] deflate(byte[] raw) {
        Deflater d = new Deflater();
        d.setInput(raw);
        d.finish();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        byte[] buf = new byte[1024];
        while (!d.finished()) {
            out.write(buf, 0, d.deflate(buf));
        }
        d.end();
        return out.toByteArray();
    }

    @Test
    void compressedBlocksDecompressInOrderWithAShortLastBlock() throws IOException {
        byte[] a = new byte[16];
        byte[] b = new byte[5];
        for (int i = 0; i < a.length; i++) {
            a[i] = (byte) i;
        }
        for (int i = 0; i < b.length; i++) {
            b[i] = (byte) (100 + i);
        }
        byte[] za = deflate(a);
        byte[] zb = deflate(b);
        byte[] payload = new byte[za.length + zb.length];
        System.arraycopy(za, 0, payload, 0, za.length);
        System.arraycopy(zb, 0, payload, za.length, zb.length);
        byte[] data = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {2, 16, 5, za.length, zb.length}, payload);
        try (InputStream in = open(BlockStream.Compressor.ZLIB, 8, data, 21, data.length)) {
            byte[] all = in.readAllBytes();
            assertEquals(21, all.length);
            for (int i = 0; i < 16; i++) {
                assertEquals(i, all[i]);
            }
            for (int i = 0; i < 5; i++) {
                assertEquals(100 + i, all[16 + i]);
            }
        }
        // the last block's size 0 means a full block: 32 bytes, more than the 21 needed, still fine
        byte[] full = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {2, 16, 0, za.length, za.length},
                concat(za, za));
        try (InputStream in = open(BlockStream.Compressor.ZLIB, 8, full, 32, full.length)) {
            assertEquals(32, in.readAllBytes().length);
        }
        // a block that inflates to fewer bytes than the header says
        byte[] lying = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {2, 16, 6, za.length, zb.length}, payload);
        IOException e = assertThrows(IOException.class, () -> open(BlockStream.Compressor.ZLIB, 8, lying, 22, lying.length).readAllBytes());
        assertTrue(e.getMessage().endsWith("corrupt zlib block 1 of array 'v': it holds 5 bytes, the header says 6"), e.getMessage());
    }

    private static byte[] concat(byte[] x, byte[] y) {
        byte[] z = new byte[x.length + y.length];
        System.arraycopy(x, 0, z, 0, x.length);
        System.arraycopy(y, 0, z, x.length, y.length);
        return z;
    }

    @Test
    void theBlockCountIsBoundedByWhatTheFileCanHold() throws IOException {
        // three header words and two size words: exactly room for 2 blocks' sizes (of 0 bytes)
        long avail = 5 * 8;
        byte[] two = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {2, 16, 0, 0, 0}, new byte[0]);
        open(BlockStream.Compressor.ZLIB, 8, two, 32, avail).close();
        byte[] three = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {3, 16, 0, 0, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, three, 32, avail)
                .endsWith("array 'v' claims 3 compressed blocks, more than the file can hold"));
        // without a known length, a count past what an int array could index
        byte[] many = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {Integer.MAX_VALUE / 8 + 1, 16, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, many, 0, -1).contains("claims " + (Integer.MAX_VALUE / 8 + 1) + " compressed blocks"));
        // no blocks, no bytes: an empty array
        byte[] none = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {0, 0, 0}, new byte[0]);
        try (InputStream in = open(BlockStream.Compressor.ZLIB, 8, none, 0, 24)) {
            assertEquals(0, in.readAllBytes().length);
        }
    }

    @Test
    void blockSizesAreBounded() throws IOException {
        // the largest block accepted, and the last block as large as a block
        byte[] max = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, MAX_BLOCK, MAX_BLOCK, 0}, new byte[0]);
        open(BlockStream.Compressor.ZLIB, 8, max, MAX_BLOCK, -1).close();
        byte[] over = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, MAX_BLOCK + 1, 0, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, over, 1, -1)
                .endsWith("array 'v' has an invalid block size " + (MAX_BLOCK + 1) + " (last block 0)"));
        byte[] lastOver = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, 16, 17, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, lastOver, 1, -1)
                .endsWith("array 'v' has an invalid block size 16 (last block 17)"));
        byte[] zeroSize = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, 0, 0, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, zeroSize, 0, -1)
                .endsWith("array 'v' has an invalid block size 0 (last block 0)"));
        // UInt64 words above 2^63 are negative longs: refused, not wrapped
        byte[] negative = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, -16, 0, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, negative, 0, -1).contains("invalid block size -16"));
        byte[] negativeCount = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {-1, 16, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, negativeCount, 0, -1).contains("claims -1 compressed blocks"));
    }

    @Test
    void theBlocksMustHoldTheExtentAndTheFileTheCompressedBytes() throws IOException {
        // 2 blocks of 16 with a last of 5: 21 bytes, exactly what is needed
        byte[] exact = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {2, 16, 5, 3, 4}, new byte[7]);
        open(BlockStream.Compressor.ZLIB, 8, exact, 21, exact.length).close();
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, exact, 22, exact.length)
                .endsWith("array 'v' holds 21 bytes, shorter than the 22 its extent needs"));
        // the compressed bytes: 7 after the header words; one short of them refused
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, exact, 21, exact.length - 1)
                .endsWith("truncated data: the compressed blocks of array 'v' need 7 bytes, the file has 6 left"));
        // a compressed block may be up to twice the largest block; one byte more is refused
        byte[] big = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, 16, 0, 2 * MAX_BLOCK}, new byte[0]);
        open(BlockStream.Compressor.ZLIB, 8, big, 16, -1).close();
        byte[] bigger = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {2, 16, 0, 1, 2 * MAX_BLOCK + 1}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, bigger, 16, -1)
                .endsWith("array 'v': block 1 claims " + (2 * MAX_BLOCK + 1) + " compressed bytes"));
        // a block cut short in the file
        byte[] cut = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, 16, 0, 10}, new byte[4]);
        IOException e = assertThrows(IOException.class, () -> open(BlockStream.Compressor.ZLIB, 8, cut, 16, -1).readAllBytes());
        assertTrue(e.getMessage().endsWith("truncated data: block 0 of array 'v' needs 10 bytes, found 4"), e.getMessage());
    }

    @Test
    void unknownCompressorsAreNamed() throws IOException {
        assertEquals(BlockStream.Compressor.NONE, BlockStream.Compressor.of(FILE, null));
        assertEquals(BlockStream.Compressor.NONE, BlockStream.Compressor.of(FILE, ""));
        assertEquals(BlockStream.Compressor.LZ4, BlockStream.Compressor.of(FILE, "vtkLZ4DataCompressor"));
        FileFormatException e = assertThrows(FileFormatException.class, () -> BlockStream.Compressor.of(FILE, "vtkZstd"));
        assertTrue(e.getMessage().startsWith(FILE + ": unknown compressor 'vtkZstd'"), e.getMessage());
    }
}
