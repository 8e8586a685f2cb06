package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.EOFException;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.channels.ClosedByInterruptException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.ZipException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The stream helpers the readers share: segments of files, skipping, cut-short compressed data, fault messages. */
class DataStreamsTest {
    @TempDir
    Path tmp;

    private static final Path FILE = Path.of("x.nrrd");

    /** A stream whose skip never moves (as some decompressors' do): skipping must read instead. */
    private static InputStream stubborn(byte[] data) {
        return new FilterInputStream(new ByteArrayInputStream(data)) {
            @Override
            public long skip(long n) {
                return 0;
            }
        };
    }

    @Test
    void skipSkipsExactlyWhatIsThereEvenWhenTheStreamWillNotSkip() throws IOException {
        byte[] data = new byte[20000];
        for (int i = 0; i < data.length; i++) {
            data[i] = (byte) i;
        }
        for (boolean skips : new boolean[] {true, false}) {
            InputStream in = skips ? new ByteArrayInputStream(data) : stubborn(data);
            assertEquals(12345, DataStreams.skip(in, 12345));
            assertEquals((byte) 12345, (byte) in.read(), "the next byte is the one after the skipped ones");
            // past the end: what was there
            assertEquals(20000 - 12346, DataStreams.skip(in, 100000));
            assertEquals(-1, in.read());
            assertEquals(0, DataStreams.skip(in, 10));
        }
        assertEquals(0, DataStreams.skip(new ByteArrayInputStream(data), 0));
    }

    @Test
    void skipGoesOnWhereAStreamSkipsLessThanAsked() throws IOException {
        byte[] data = new byte[100];
        for (int i = 0; i < data.length; i++) {
            data[i] = (byte) i;
        }
        InputStream in = new FilterInputStream(new ByteArrayInputStream(data)) {
            @Override
            public long skip(long n) throws IOException {
                return super.skip(Math.min(n, 3));
            }
        };
        assertEquals(50, DataStreams.skip(in, 50));
        assertEquals(50, in.read());
    }

    @Test
    void segmentsCloseEveryFileTheyOpened() throws IOException {
        Path a = tmp.resolve("a.raw");
        Files.write(a, new byte[] {1, 2, 3, 4, 5, 6});
                try (InputStream in = DataStreams.concatenate(List.of(new DataStreams.Segment(a, 0, 2), new DataStreams.Segment(a, 2, 2),
                new DataStreams.Segment(a, 4, 2)))) {
            assertArrayEquals(new byte[] {1, 2, 3, 4, 5, 6}, in.readNBytes(6));
            assertEquals(1, OpenFiles.under(tmp), "one segment's file open at a time");
        }
        assertEquals(0, OpenFiles.under(tmp), "none open after close");
    }

    @Test
    void skipStopsWhenTheLoadIsCancelled() {
        Thread.currentThread().interrupt();
        try {
            assertThrows(InterruptedIOException.class, () -> DataStreams.skip(new ByteArrayInputStream(new byte[10]), 5));
        } finally {
            Thread.interrupted();
        }
    }

    @Test
    void segmentsOfFilesReadOneAfterAnotherAndAShortFileEndsTheData() throws IOException {
        Path a = tmp.resolve("a.raw");
        Path b = tmp.resolve("b.raw");
        Files.write(a, new byte[] {1, 2, 3, 4, 5, 6});
        Files.write(b, new byte[] {7, 8, 9});
        try (InputStream in = DataStreams.concatenate(List.of(new DataStreams.Segment(a, 1, 3), new DataStreams.Segment(b, 0, 2),
                new DataStreams.Segment(a, 5, 1)))) {
            assertArrayEquals(new byte[] {2, 3, 4, 7, 8, 6}, in.readAllBytes());
            assertEquals(-1, in.read());
        }
        try (InputStream in = DataStreams.concatenate(List.of(new DataStreams.Segment(b, 1, 10), new DataStreams.Segment(a, 0, 2)))) {
            // b holds 2 bytes from 1, not 10: the data end there, the next segment is not read
            byte[] got = new byte[4];
            assertEquals(2, in.read(got, 0, 4));
            assertArrayEquals(new byte[] {8, 9, 0, 0}, got);
            assertEquals(-1, in.read(got, 0, 4));
            assertEquals(-1, in.read());
        }
        try (InputStream in = DataStreams.concatenate(List.of(new DataStreams.Segment(a, 0, 2)))) {
            assertEquals(1, in.read());
            assertEquals(0, in.read(new byte[4], 0, 0));
            assertEquals(2, in.read());
            assertEquals(-1, in.read());
        }
    }

    @Test
    void aCutShortCompressedStreamEndsInsteadOfThrowing() throws IOException {
        InputStream cut = new InputStream() {
            private int n;

            @Override
            public int read() throws IOException {
                if (n++ < 2) {
                    return 42;
                }
                throw new EOFException("Unexpected end of ZLIB input stream");
            }

            @Override
            public int read(byte[] b, int off, int len) throws IOException {
                int c = read();
                b[off] = (byte) c;
                return 1;
            }
        };
        InputStream in = DataStreams.endAtEof(cut);
        assertEquals(42, in.read());
        assertEquals(1, in.read(new byte[3], 0, 3));
        assertEquals(-1, in.read(new byte[3], 0, 3));
        assertEquals(-1, in.read());
    }

    @Test
    void gzipIsKnownByItsMagicNumber() {
        assertTrue(DataStreams.isGzip(new byte[] {0x1F, (byte) 0x8B, 8}));
        assertFalse(DataStreams.isGzip(new byte[] {0x1F}));
        assertFalse(DataStreams.isGzip(new byte[] {0x1F, (byte) 0x8C}));
        assertFalse(DataStreams.isGzip(new byte[] {0x1E, (byte) 0x8B}));
    }

    @Test
    void faultsBecomeOneLineMessagesThatNameTheFile() {
        FileFormatException own = new FileFormatException(FILE, "bad header");
        assertSame(own, DataStreams.fault(FILE, "gzip", own));
        InterruptedIOException cancelled = new InterruptedIOException("load cancelled");
        assertSame(cancelled, DataStreams.fault(FILE, null, cancelled));
        IOException byInterrupt = DataStreams.fault(FILE, null, new ClosedByInterruptException());
        assertInstanceOf(InterruptedIOException.class, byInterrupt);
        assertInstanceOf(ClosedByInterruptException.class, byInterrupt.getCause());

        IOException zip = DataStreams.fault(FILE, "gzip", new ZipException("invalid block type"));
        assertEquals(FILE + ": corrupt gzip data: invalid block type", zip.getMessage());
        IOException zipUnnamed = DataStreams.fault(FILE, null, new ZipException("bad"));
        assertEquals(FILE + ": corrupt compressed data: bad", zipUnnamed.getMessage());
        // a decompressor's runtime failure is corrupt data; without a compression it is a plain read failure
        IOException runtime = DataStreams.fault(FILE, "bzip2", new IllegalStateException("bad\nstate"));
        assertEquals(FILE + ": corrupt bzip2 data: bad state", runtime.getMessage());
        IOException plain = DataStreams.fault(FILE, null, new IOException("disk\nerror"));
        assertInstanceOf(FileFormatException.class, plain);
        assertEquals(FILE + ": cannot read: disk error", plain.getMessage());
        // while the thread is interrupted, any failure is the cancellation
        Thread.currentThread().interrupt();
        try {
            assertInstanceOf(InterruptedIOException.class, DataStreams.fault(FILE, null, new IOException("x")));
        } finally {
            Thread.interrupted();
        }
    }
}
