package volvis.io;

import java.io.EOFException;
import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.ClosedByInterruptException;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import java.util.zip.ZipException;

/**
 * Byte sources the NIfTI and MetaImage readers share: ranges of files read as one stream, a
 * compressed stream whose early end reads as the end of data (so that the field decoder reports the
 * truncation with expected and found bytes), and the mapping of low-level failures to one-line
 * {@link FileFormatException}s.
 */
final class DataStreams {
    private DataStreams() {
    }

    /** {@code length} bytes of {@code file} from byte {@code start}. */
    record Segment(Path file, long start, long length) {
    }

    /** True if {@code head} starts with gzip's magic number (1f 8b). */
    static boolean isGzip(byte[] head) {
        return head.length >= 2 && (head[0] & 0xFF) == 0x1F && (head[1] & 0xFF) == 0x8B;
    }

    /** The segments one after another, each opened when the previous one is used up. */
    static InputStream concatenate(List<Segment> segments) {
        return new BulkInputStream() {
            private int next;
            private FileChannel channel;
            private long left;

            @Override
            public int read(byte[] b, int off, int len) throws IOException {
                if (len == 0) {
                    return 0;
                }
                while (channel == null || left == 0) {
                    close();
                    if (next == segments.size()) {
                        return -1;
                    }
                    Segment s = segments.get(next++);
                    channel = FileChannel.open(s.file(), StandardOpenOption.READ);
                    channel.position(s.start());
                    left = s.length();
                }
                int r = channel.read(ByteBuffer.wrap(b, off, (int) Math.min(len, left)));
                if (r < 0) {
                    // the file is shorter than its segment: the decoder reports the bytes it got
                    left = 0;
                    next = segments.size();
                    return -1;
                }
                left -= r;
                return r;
            }

            @Override
            public void close() throws IOException {
                if (channel != null) {
                    channel.close();
                    channel = null;
                }
            }
        };
    }

    /** {@code in}, with the EOFException that gzip and zlib streams throw when cut short read as the end of data. */
    static InputStream endAtEof(InputStream in) {
        return new FilterInputStream(in) {
            @Override
            public int read() throws IOException {
                try {
                    return super.read();
                } catch (EOFException e) {
                    return -1;
                }
            }

            @Override
            public int read(byte[] b, int off, int len) throws IOException {
                try {
                    return super.read(b, off, len);
                } catch (EOFException e) {
                    return -1;
                }
            }
        };
    }

    /** Skips up to {@code n} bytes of {@code in}; returns how many were there (fewer at the end of the stream). */
    static long skip(InputStream in, long n) throws IOException {
        byte[] scratch = null;
        long done = 0;
        while (done < n) {
            if (Thread.currentThread().isInterrupted()) {
                throw new InterruptedIOException("load cancelled");
            }
            long s = in.skip(n - done);
            if (s > 0) {
                done += s;
                continue;
            }
            // skip may return 0 without being at the end; one read tells
            if (scratch == null) {
                scratch = new byte[8192];
            }
            int r = in.read(scratch, 0, (int) Math.min(scratch.length, n - done));
            if (r < 0) {
                break;
            }
            done += r;
        }
        return done;
    }

    /**
     * The exception to throw for {@code e}, raised while reading {@code file}: a cancelled load stays
     * an {@link InterruptedIOException}, a {@link FileFormatException} stays as it is, a zlib or gzip
     * failure becomes "corrupt {@code compression} data", anything else "cannot read".
     */
    static IOException fault(Path file, String compression, Exception e) {
        if (e instanceof FileFormatException f) {
            return f;
        }
        if (e instanceof InterruptedIOException i) {
            return i;
        }
        if (e instanceof ClosedByInterruptException || Thread.currentThread().isInterrupted()) {
            InterruptedIOException i = new InterruptedIOException("load cancelled");
            i.initCause(e);
            return i;
        }
        if (e instanceof ZipException || (compression != null && e instanceof RuntimeException)) {
            return new FileFormatException(file, "corrupt " + (compression == null ? "compressed" : compression)
                    + " data: " + VolumeIO.oneLine(e), e);
        }
        return new FileFormatException(file, VolumeIO.cannotRead(file, e), e);
    }
}
