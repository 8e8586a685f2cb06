package volvis.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.Channels;
import java.nio.channels.ReadableByteChannel;
import volvis.volume.DataType;

/**
 * Turns raw samples of a {@link DataType} into floats: from a channel or stream in chunks with
 * progress, or from a buffer in memory. Optionally keeps only every {@code stride}-th sample starting
 * at {@code first}, for interleaved components.
 */
public final class SampleDecoder {
    private static final int CHUNK = 1 << 20;

    private SampleDecoder() {
    }

    /**
     * Fills {@code dest} from {@code in}. Returns the number of bytes read, which is less than
     * needed only if the channel ended early (the caller reports the truncation).
     */
    public static long decode(ReadableByteChannel in, DataType type, ByteOrder order, float[] dest, LoadProgress progress)
            throws IOException {
        return decode(in, type, order, dest, 0, 1, progress);
    }

    public static long decode(InputStream in, DataType type, ByteOrder order, float[] dest, LoadProgress progress)
            throws IOException {
        return decode(Channels.newChannel(in), type, order, dest, 0, 1, progress);
    }

    /**
     * Reads {@code dest.length * stride} samples from {@code in} and keeps sample {@code first} of each
     * group of {@code stride} (one component of interleaved vectors). Returns the bytes read.
     */
    public static long decode(ReadableByteChannel in, DataType type, ByteOrder order, float[] dest, int first, int stride,
                              LoadProgress progress) throws IOException {
        int bps = type.bytesPerSample();
        int group = bps * stride;
        long needed = (long) dest.length * group;
        ByteBuffer buf = ByteBuffer.allocate(Math.max(group, CHUNK - CHUNK % group)).order(order);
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
            next = convert(buf, type, dest, next, first, stride);
            buf.compact();
            progress.update((double) readTotal / needed);
        }
        return readTotal;
    }

    /** Decodes whole groups of samples from {@code buf} into {@code dest} from index {@code at}; returns the next index. */
    public static int convert(ByteBuffer buf, DataType type, float[] dest, int at, int first, int stride) {
        int bps = type.bytesPerSample();
        int group = bps * stride;
        int skipBefore = first * bps;
        int skipAfter = (stride - first - 1) * bps;
        if (stride == 1) {
            return convertContiguous(buf, type, dest, at);
        }
        while (buf.remaining() >= group && at < dest.length) {
            if (skipBefore > 0) {
                buf.position(buf.position() + skipBefore);
            }
            dest[at++] = read(buf, type);
            if (skipAfter > 0) {
                buf.position(buf.position() + skipAfter);
            }
        }
        return at;
    }

    // one loop per type, so that the common case runs without a switch per sample
    private static int convertContiguous(ByteBuffer buf, DataType type, float[] dest, int at) {
        int n = Math.min(dest.length - at, buf.remaining() / type.bytesPerSample());
        int end = at + n;
        switch (type) {
            case BYTE -> {
                while (at < end) {
                    dest[at++] = buf.get() & 0xFF;
                }
            }
            case SHORT -> {
                while (at < end) {
                    dest[at++] = buf.getShort();
                }
            }
            case USHORT -> {
                while (at < end) {
                    dest[at++] = buf.getShort() & 0xFFFF;
                }
            }
            case FLOAT -> {
                while (at < end) {
                    dest[at++] = buf.getFloat();
                }
            }
            default -> {
                while (at < end) {
                    dest[at++] = read(buf, type);
                }
            }
        }
        return at;
    }

    /** One sample of {@code type} from {@code buf}, as a float. */
    public static float read(ByteBuffer buf, DataType type) {
        return switch (type) {
            case BYTE -> buf.get() & 0xFF;
            case CHAR -> buf.get();
            case SHORT -> buf.getShort();
            case USHORT -> buf.getShort() & 0xFFFF;
            case INT -> buf.getInt();
            case UINT -> buf.getInt() & 0xFFFFFFFFL;
            case LONG -> buf.getLong();
            case ULONG -> unsignedToFloat(buf.getLong());
            case FLOAT -> buf.getFloat();
            case DOUBLE -> (float) buf.getDouble();
        };
    }

    private static float unsignedToFloat(long v) {
        return v >= 0 ? v : (float) ((v >>> 1) * 2.0 + (v & 1));
    }
}
