package volvis.io;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.ReadableByteChannel;
import volvis.volume.DataType;

/** Reads raw samples of a {@link DataType} from a channel into floats, in chunks, with progress. */
final class SampleDecoder {
    private static final int CHUNK = 1 << 20;

    private SampleDecoder() {
    }

    /**
     * Fills {@code dest} from {@code in}. Returns the number of bytes read, which is less than
     * needed only if the channel ended early (the caller reports the truncation).
     */
    static long decode(ReadableByteChannel in, DataType type, ByteOrder order, float[] dest, LoadProgress progress)
            throws IOException {
        int bps = type.bytesPerSample();
        long needed = (long) dest.length * bps;
        ByteBuffer buf = ByteBuffer.allocate(CHUNK - CHUNK % bps).order(order);
        long readTotal = 0;
        int next = 0;
        while (next < dest.length) {
            if (Thread.currentThread().isInterrupted()) {
                throw new InterruptedIOException("load cancelled");
            }
            long remaining = needed - readTotal;
            if (buf.remaining() > remaining) {
                buf.limit(buf.position() + (int) remaining);
            }
            int r = in.read(buf);
            if (r < 0) {
                break;
            }
            readTotal += r;
            buf.flip();
            next = convert(buf, type, dest, next);
            buf.compact();
            progress.update((double) readTotal / needed);
        }
        return readTotal;
    }

    private static int convert(ByteBuffer buf, DataType type, float[] dest, int at) {
        switch (type) {
            case BYTE -> {
                while (buf.remaining() >= 1) {
                    dest[at++] = buf.get() & 0xFF;
                }
            }
            case SHORT -> {
                while (buf.remaining() >= 2) {
                    dest[at++] = buf.getShort();
                }
            }
            case USHORT -> {
                while (buf.remaining() >= 2) {
                    dest[at++] = buf.getShort() & 0xFFFF;
                }
            }
            case INT -> {
                while (buf.remaining() >= 4) {
                    dest[at++] = buf.getInt();
                }
            }
            case FLOAT -> {
                while (buf.remaining() >= 4) {
                    dest[at++] = buf.getFloat();
                }
            }
            default -> throw new AssertionError(type);
        }
        return at;
    }
}
