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
import java.util.List;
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
            // a count larger than the extent needs is taken while the file holds it, refused past the file's end
            byte[] longer = bytes(word, ByteOrder.LITTLE_ENDIAN, new long[] {12}, new byte[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
            open(BlockStream.Compressor.NONE, word, longer, 8, word + 12).close();
            // one byte more than the file has left is past its end
            byte[] oneMore = bytes(word, ByteOrder.LITTLE_ENDIAN, new long[] {13}, new byte[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
            assertTrue(refusal(BlockStream.Compressor.NONE, word, oneMore, 8, word + 12)
                    .endsWith("array 'v' claims 13 bytes, more than the file has left (12)"));
            byte[] huge = bytes(word, ByteOrder.LITTLE_ENDIAN, new long[] {0xFFFFFFF0L}, payload);
            assertTrue(refusal(BlockStream.Compressor.NONE, word, huge, 8, word + 8)
                    .endsWith("array 'v' claims 4294967280 bytes, more than the file has left (8)"));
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
        return deflate(raw, new Deflater());
    }

    private static byte[] deflate(byte[] raw, Deflater d) {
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
        long max = BlockStream.MAX_BLOCKS;
        byte[] many = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {max + 1, 16, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, many, 0, -1).contains("claims " + (max + 1) + " compressed blocks"));
        // and as many as allowed, with the file's length known and large enough: taken, so the block sizes are read next
        byte[] most = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {max, 16, 0}, new byte[0]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, most, 0, (3 + max) * 8 + 1000)
                .endsWith("truncated data: the header of array 'v' ends early"));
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
    void aFileWithNothingLeftHoldsNoArray() throws IOException {
        byte[] plain = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {8}, new byte[8]);
        assertTrue(refusal(BlockStream.Compressor.NONE, 8, plain, 8, 0).endsWith("array 'v' needs 8 bytes, the file has 0 left"));
        byte[] packed = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {2, 16, 5, 3, 4}, new byte[7]);
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, packed, 21, 0).endsWith("array 'v' claims 2 compressed blocks, more than the file can hold"));
        // room for the header words and nothing after them
        assertTrue(refusal(BlockStream.Compressor.ZLIB, 8, packed, 21, 5 * 8)
                .endsWith("truncated data: the compressed blocks of array 'v' need 7 bytes, the file has 0 left"));
    }

    /** A stream of {@code blocks} (each given as its raw bytes) compressed by {@code c}, with a last block of {@code last}. */
    private static InputStream blocks(BlockStream.Compressor c, VtiWriter.Compressor w, long blockSize, long last, byte[]... raw)
            throws IOException {
        VtiWriter writer = new VtiWriter();
        writer.compressor = w;
        long[] header = new long[3 + raw.length];
        header[0] = raw.length;
        header[1] = blockSize;
        header[2] = last;
        byte[] payload = new byte[0];
        for (int b = 0; b < raw.length; b++) {
            byte[] z = writer.compress(raw[b]);
            header[3 + b] = z.length;
            payload = concat(payload, z);
        }
        byte[] data = bytes(8, ByteOrder.LITTLE_ENDIAN, header, payload);
        long size = (raw.length - 1) * blockSize + (last == 0 ? blockSize : last);
        return open(c, 8, data, size, data.length);
    }

    private static byte[] counting(int n, int from) {
        byte[] b = new byte[n];
        for (int i = 0; i < n; i++) {
            b[i] = (byte) (from + i);
        }
        return b;
    }

    @Test
    void readsOfAnySizeGiveTheBlocksInOrderThenTheEnd() throws IOException {
        for (VtiWriter.Compressor w : VtiWriter.Compressor.values()) {
            if (w == VtiWriter.Compressor.NONE) {
                continue;
            }
            BlockStream.Compressor c = BlockStream.Compressor.valueOf(w.name());
            try (InputStream in = blocks(c, w, 16, 5, counting(16, 0), counting(16, 16), counting(5, 32))) {
                byte[] got = new byte[37];
                int at = 0;
                for (int r; (r = in.read(got, at, Math.min(3, got.length - at))) > 0; ) {
                    assertTrue(r <= 3, w + ": at most what was asked");
                    at += r;
                }
                assertEquals(37, at, w.toString());
                assertArrayEquals(counting(37, 0), got, w.toString());
                assertEquals(-1, in.read(new byte[4], 0, 4), w + ": the end stays the end");
            }
        }
    }

    @Test
    void largeBlocksOfIncompressibleDataComeOutWhole() throws IOException {
        // zlib fills the block before it has read the end of its stream: that is not data beyond the block
        byte[] a = new byte[100_000];
        byte[] b = new byte[30_000];
        java.util.Random rnd = new java.util.Random(3);
        rnd.nextBytes(a);
        rnd.nextBytes(b);
        for (VtiWriter.Compressor w : List.of(VtiWriter.Compressor.ZLIB, VtiWriter.Compressor.LZMA, VtiWriter.Compressor.LZ4)) {
            try (InputStream in = blocks(BlockStream.Compressor.valueOf(w.name()), w, a.length, b.length, a, b)) {
                assertArrayEquals(concat(a, b), in.readAllBytes(), w.toString());
            }
        }
    }

    @Test
    void aBlockHoldingMoreOrLessThanItsHeaderSaysIsCorrupt() throws IOException {
        // more: the last block is said to hold 5 bytes, its data hold 16 (zlib and lzma read on; lz4 stops itself)
        for (VtiWriter.Compressor w : List.of(VtiWriter.Compressor.ZLIB, VtiWriter.Compressor.LZMA, VtiWriter.Compressor.LZ4)) {
            BlockStream.Compressor c = BlockStream.Compressor.valueOf(w.name());
            // the byte past the header's five is 0, which is a byte like any other
            IOException e = assertThrows(IOException.class, () -> blocks(c, w, 16, 5, counting(16, 0), counting(16, -5)).readAllBytes());
            String name = w.name().toLowerCase(java.util.Locale.ROOT);
            assertTrue(e.getMessage().startsWith(FILE + ": corrupt " + name + " block 1 of array 'v': "), e.getMessage());
            if (w != VtiWriter.Compressor.LZ4) {
                assertTrue(e.getMessage().endsWith("it holds more bytes, the header says 5"), e.getMessage());
            }
        }
        // less: zlib data cut short (a stored block, so that the bytes before the cut come out whole) ...
        byte[] stored = deflate(counting(16, 0), new Deflater(Deflater.NO_COMPRESSION));
        byte[] cut = java.util.Arrays.copyOf(stored, 2 + 5 + 10);
        byte[] cutData = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, 16, 0, cut.length}, cut);
        IOException e = assertThrows(IOException.class, () -> open(BlockStream.Compressor.ZLIB, 8, cutData, 16, cutData.length).readAllBytes());
        assertTrue(e.getMessage().endsWith("corrupt zlib block 0 of array 'v': it holds 10 bytes, the header says 16"), e.getMessage());
        // ... or compressed against a dictionary the file does not give
        Deflater withDictionary = new Deflater();
        withDictionary.setDictionary(new byte[] {1, 2, 3});
        byte[] z = deflate(counting(16, 0), withDictionary);
        byte[] dictData = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {1, 16, 0, z.length}, z);
        e = assertThrows(IOException.class, () -> open(BlockStream.Compressor.ZLIB, 8, dictData, 16, dictData.length).readAllBytes());
        assertTrue(e.getMessage().endsWith("corrupt zlib block 0 of array 'v': it holds 0 bytes, the header says 16"), e.getMessage());
    }

    @Test
    void closingTheBlocksClosesTheFile() throws IOException {
        for (BlockStream.Compressor c : List.of(BlockStream.Compressor.ZLIB, BlockStream.Compressor.LZ4)) {
            boolean[] closed = {false};
            byte[] data = bytes(8, ByteOrder.LITTLE_ENDIAN, new long[] {0, 0, 0}, new byte[0]);
            InputStream file = new ByteArrayInputStream(data) {
                @Override
                public void close() {
                    closed[0] = true;
                }
            };
            BlockStream.open(FILE, "v", file, c, 8, ByteOrder.LITTLE_ENDIAN, 0, data.length).close();
            assertTrue(closed[0], c.toString());
        }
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
