package volvis.io;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Locale;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;
import net.jpountz.lz4.LZ4Exception;
import net.jpountz.lz4.LZ4Factory;
import net.jpountz.lz4.LZ4SafeDecompressor;
import org.tukaani.xz.XZInputStream;

/**
 * One binary array of a VTK XML file, from its header on: the bytes of the array, checked against
 * what its extent needs, decompressed block by block as they are read.
 *
 * <p>Layout (VTK's file-formats documentation): uncompressed, one header word holds the byte count,
 * then the bytes. Compressed, the header is [number of blocks, uncompressed block size, uncompressed
 * size of the last block (0: a full block), compressed size of each block], then the compressed
 * blocks one after the other. Header words are UInt32 or UInt64 ({@code header_type}) in the file's
 * byte order. zlib blocks are inflated by the JDK, LZ4 blocks (raw LZ4 block format) by lz4-java's
 * bounds-checked Java decompressor, LZMA blocks (.xz streams, as liblzma's easy encoder writes them)
 * by XZ for Java.
 */
final class BlockStream {
    enum Compressor {
        NONE, ZLIB, LZ4, LZMA;

        static Compressor of(Path file, String name) throws FileFormatException {
            if (name == null || name.isEmpty()) {
                return NONE;
            }
            return switch (name) {
                case "vtkZLibDataCompressor" -> ZLIB;
                case "vtkLZ4DataCompressor" -> LZ4;
                case "vtkLZMADataCompressor" -> LZMA;
                default -> throw new FileFormatException(file, "unknown compressor '" + name
                        + "' (VolVis reads vtkZLibDataCompressor, vtkLZ4DataCompressor, vtkLZMADataCompressor)");
            };
        }
    }

    /** Largest block size accepted; VTK writes 32 KiB blocks by default. */
    private static final long MAX_BLOCK = 1L << 28;
    /**
     * The most blocks an array may have: VTK writes blocks of 32 KiB, so the largest volume VolVis holds
     * (2^31 voxels) as three components of doubles (48 GiB) takes 1.5 x 2^20 of them; a scalar array of
     * floats takes 2^18, which leaves room for blocks down to 2 KiB.
     */
    static final long MAX_BLOCKS = 1L << 22;
    /** XZ for Java refuses streams that would need more memory than this (KiB) for their dictionary. */
    private static final int XZ_MEMORY_LIMIT_KIB = 256 * 1024;
    /** What a block decompresses to when it holds more bytes than its header says. */
    private static final int MORE = -1;

    private BlockStream() {
    }

    /**
     * The array's bytes, exactly {@code needed} of them, from {@code in} positioned at its header.
     * {@code available} bounds the bytes that can follow (the rest of the file), or is −1 if unknown.
     */
    static InputStream open(Path file, String array, InputStream in, Compressor compressor, int wordSize, ByteOrder order,
                            long needed, long available) throws IOException {
        if (compressor == Compressor.NONE) {
            long n = word(file, array, in, wordSize, order);
            if (n < needed) {
                throw new FileFormatException(file, String.format(Locale.ROOT,
                        "array '%s' holds %d bytes, shorter than the %d its extent needs", array, n, needed));
            }
            if (available >= 0 && needed > available - wordSize) {
                throw new FileFormatException(file, String.format(Locale.ROOT,
                        "truncated data: array '%s' needs %d bytes, the file has %d left", array, needed, Math.max(0, available - wordSize)));
            }
            if (available >= 0 && n > available - wordSize) {
                // a count past the file's end: the word is damaged, though the extent's bytes are there
                throw new FileFormatException(file, String.format(Locale.ROOT,
                        "array '%s' claims %d bytes, more than the file has left (%d)", array, n, Math.max(0, available - wordSize)));
            }
            return in;
        }
        long blocks = word(file, array, in, wordSize, order);
        long blockSize = word(file, array, in, wordSize, order);
        long last = word(file, array, in, wordSize, order);
        long headerLimit = available >= 0 ? (available - 3L * wordSize) / wordSize : MAX_BLOCKS;
        if (blocks < 0 || blocks > headerLimit || blocks > MAX_BLOCKS) {
            throw new FileFormatException(file, String.format(Locale.ROOT,
                    "array '%s' claims %d compressed blocks, more than the file can hold", array, blocks));
        }
        if (blockSize < 0 || blockSize > MAX_BLOCK || last < 0 || last > blockSize || (blocks > 0 && blockSize == 0)) {
            throw new FileFormatException(file, String.format(Locale.ROOT,
                    "array '%s' has an invalid block size %d (last block %d)", array, blockSize, last));
        }
        long total = blocks == 0 ? 0 : (blocks - 1) * blockSize + (last == 0 ? blockSize : last);
        if (total < needed) {
            throw new FileFormatException(file, String.format(Locale.ROOT,
                    "array '%s' holds %d bytes, shorter than the %d its extent needs", array, total, needed));
        }
        long[] sizes = new long[(int) blocks];
        long sum = 0;
        for (int b = 0; b < blocks; b++) {
            sizes[b] = word(file, array, in, wordSize, order);
            if (sizes[b] < 0 || sizes[b] > 2 * MAX_BLOCK) {
                throw new FileFormatException(file, String.format(Locale.ROOT,
                        "array '%s': block %d claims %d compressed bytes", array, b, sizes[b]));
            }
            sum += sizes[b];
        }
        long after = available >= 0 ? available - (3L + blocks) * wordSize : -1;
        if (after >= 0 && sum > after) {
            throw new FileFormatException(file, String.format(Locale.ROOT,
                    "truncated data: the compressed blocks of array '%s' need %d bytes, the file has %d left", array, sum, after));
        }
        return new Decompressing(file, array, in, compressor, blockSize, last, sizes);
    }

    private static long word(Path file, String array, InputStream in, int wordSize, ByteOrder order) throws IOException {
        byte[] b = in.readNBytes(wordSize);
        if (b.length < wordSize) {
            throw new FileFormatException(file, "truncated data: the header of array '" + array + "' ends early");
        }
        ByteBuffer bb = ByteBuffer.wrap(b).order(order);
        return wordSize == 8 ? bb.getLong() : bb.getInt() & 0xFFFFFFFFL;
    }

    /** The uncompressed bytes of the blocks, one block held at a time. */
    private static final class Decompressing extends BulkInputStream {
        private final Path file;
        private final String array;
        private final InputStream in;
        private final Compressor compressor;
        private final long blockSize;
        private final long last;
        private final long[] sizes;
        private final Inflater inflater;
        private final LZ4SafeDecompressor lz4;
        private int next;
        private byte[] block = new byte[0];
        private int pos;
        private int end;

        Decompressing(Path file, String array, InputStream in, Compressor compressor, long blockSize, long last, long[] sizes) {
            this.file = file;
            this.array = array;
            this.in = in;
            this.compressor = compressor;
            this.blockSize = blockSize;
            this.last = last;
            this.sizes = sizes;
            this.inflater = compressor == Compressor.ZLIB ? new Inflater() : null;
            this.lz4 = compressor == Compressor.LZ4 ? LZ4Factory.safeInstance().safeDecompressor() : null;
        }

        private boolean nextBlock() throws IOException {
            if (next >= sizes.length) {
                return false;
            }
            int b = next++;
            int size = (int) (b == sizes.length - 1 && last != 0 ? last : blockSize);
            byte[] packed = in.readNBytes((int) sizes[b]);
            if (packed.length < sizes[b]) {
                throw new FileFormatException(file, String.format(Locale.ROOT,
                        "truncated data: block %d of array '%s' needs %d bytes, found %d", b, array, sizes[b], packed.length));
            }
            if (block.length < size) {
                block = new byte[size];
            }
            int got;
            try {
                got = switch (compressor) {
                    case ZLIB -> {
                        inflater.reset();
                        inflater.setInput(packed);
                        int n = 0;
                        while (n < size && !inflater.finished()) {
                            int r = inflater.inflate(block, n, size - n);
                            if (r == 0 && (inflater.needsInput() || inflater.needsDictionary())) {
                                break;
                            }
                            n += r;
                        }
                        // a block that inflates to more than the header says is as corrupt as one that inflates to less
                        yield n == size && inflater.inflate(new byte[1]) > 0 ? MORE : n;
                    }
                    case LZ4 -> lz4.decompress(packed, 0, packed.length, block, 0, size);
                    case LZMA -> {
                        try (InputStream x = new XZInputStream(new ByteArrayInputStream(packed), XZ_MEMORY_LIMIT_KIB)) {
                            int n = x.readNBytes(block, 0, size);
                            yield n == size && x.read() >= 0 ? MORE : n;
                        }
                    }
                    case NONE -> throw new AssertionError();
                };
            } catch (DataFormatException | LZ4Exception | IOException | ArrayIndexOutOfBoundsException e) {
                throw new FileFormatException(file, String.format(Locale.ROOT, "corrupt %s block %d of array '%s': %s",
                        compressor.name().toLowerCase(Locale.ROOT), b, array, VolumeIO.oneLine(e)), e);
            }
            if (got != size) {
                throw new FileFormatException(file, String.format(Locale.ROOT,
                        "corrupt %s block %d of array '%s': it holds %s bytes, the header says %d",
                        compressor.name().toLowerCase(Locale.ROOT), b, array, got == MORE ? "more" : Integer.toString(got), size));
            }
            pos = 0;
            end = size;
            return true;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            if (len == 0) {
                return 0;
            }
            while (pos == end) {
                if (!nextBlock()) {
                    return -1;
                }
            }
            int k = Math.min(len, end - pos);
            System.arraycopy(block, pos, b, off, k);
            pos += k;
            return k;
        }

        @Override
        public void close() throws IOException {
            if (inflater != null) {
                inflater.end();
            }
            in.close();
        }
    }
}
