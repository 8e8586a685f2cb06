package volvis.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.channels.Channels;
import java.nio.channels.ReadableByteChannel;
import java.nio.file.Path;
import java.util.Locale;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.MemoryBudget;
import volvis.volume.Volume;

/**
 * What every reader does once it has found a field's bytes: check that the volume fits before
 * allocating, decode one component (or the magnitude) of an array of interleaved tuples, report a
 * short array as truncated, and build the {@link Volume}.
 */
public final class FieldDecoder {
    private static final int MAGNITUDE_CHUNK = 1 << 16;

    private FieldDecoder() {
    }

    /**
     * A floating-point number written as text, also in the spellings C's printf and numpy give the special values
     * ({@code nan}, {@code -nan}, {@code inf}, {@code -inf}, {@code infinity}, in any case) beside Java's own.
     *
     * @throws NumberFormatException when {@code t} is none of these
     */
    static double parseFloating(String t) {
        return switch (t.toLowerCase(Locale.ROOT)) {
            case "nan", "-nan", "+nan" -> Double.NaN;
            case "inf", "+inf", "infinity", "+infinity" -> Double.POSITIVE_INFINITY;
            case "-inf", "-infinity" -> Double.NEGATIVE_INFINITY;
            default -> Double.parseDouble(t);
        };
    }

    /**
     * n = nx ny nz voxels, checked: a product that overflows or passes the largest array is a
     * {@link FileFormatException} naming the file.
     */
    public static long voxelCount(Path file, long nx, long ny, long nz) throws FileFormatException {
        long n;
        try {
            n = Math.multiplyExact(Math.multiplyExact(nx, ny), nz);
        } catch (ArithmeticException e) {
            n = Long.MAX_VALUE;
        }
        if (nx < 1 || ny < 1 || nz < 1) {
            throw new FileFormatException(file, String.format(Locale.ROOT, "dims %d x %d x %d must each be positive", nx, ny, nz));
        }
        if (n > MemoryBudget.MAX_ARRAY_LENGTH) {
            throw new FileFormatException(file, String.format(Locale.ROOT,
                    "dims %d x %d x %d give more voxels than a volume can hold (at most %d)", nx, ny, nz, MemoryBudget.MAX_ARRAY_LENGTH));
        }
        return n;
    }

    /** Refuses, with a one-line message naming the file, {@code bytes} the heap cannot hold now. */
    public static void checkFits(Path file, Grid grid, long bytes) throws FileFormatException {
        String refusal = MemoryBudget.refusal(bytes);
        if (refusal != null) {
            throw new FileFormatException(file, String.format(Locale.ROOT, "%d x %d x %d voxels %s", grid.nx(), grid.ny(), grid.nz(), refusal));
        }
    }

    /** A float array for a volume on {@code grid}, refused with a one-line message if the heap cannot hold it. */
    public static float[] allocate(Path file, Grid grid) throws FileFormatException {
        return allocate(file, grid, 0);
    }

    /** As {@link #allocate(Path, Grid)}, with {@code extraBytes} more needed at the same time (buffers, a decompressed block). */
    public static float[] allocate(Path file, Grid grid, long extraBytes) throws FileFormatException {
        long n = voxelCount(file, grid.nx(), grid.ny(), grid.nz());
        checkFits(file, grid, 4 * n + Math.max(0, extraBytes));
        try {
            return new float[(int) n];
        } catch (OutOfMemoryError e) {
            // the check above counts free bytes, but the heap may still lack one contiguous block that large
            throw noContiguousBlock(file, grid);
        }
    }

    /** The failure of an allocation of {@code grid}'s floats that {@link #checkFits} let through. */
    static FileFormatException noContiguousBlock(Path file, Grid grid) {
        return new FileFormatException(file, String.format(Locale.ROOT,
                "%d x %d x %d voxels need %s, more than the heap can give in one block (raise -Xmx)",
                grid.nx(), grid.ny(), grid.nz(), MemoryBudget.formatBytes(4 * grid.voxelCount())));
    }

    /**
     * Reads field {@code f} of a volume on {@code grid} from {@code in}, which holds the array's
     * n x components samples of {@code type} in {@code order}; the field's component, or the
     * magnitude, is kept. A stream that ends early is reported as truncated, naming {@code file}.
     */
    public static Volume read(Path file, Grid grid, FieldInfo f, DataType type, ByteOrder order, InputStream in,
                              LoadProgress progress) throws IOException {
        return read(file, grid, f, type, order, Channels.newChannel(in), progress);
    }

    public static Volume read(Path file, Grid grid, FieldInfo f, DataType type, ByteOrder order, ReadableByteChannel in,
                              LoadProgress progress) throws IOException {
        float[] values = allocate(file, grid);
        int c = f.components();
        long needed = (long) values.length * c * type.bytesPerSample();
        long got;
        if (f.component() != FieldInfo.MAGNITUDE) {
            got = SampleDecoder.decode(in, type, order, values, f.component(), c, progress);
        } else {
            got = magnitude(in, type, order, c, values, progress);
        }
        if (got < needed) {
            throw new FileFormatException(file, String.format(Locale.ROOT, "truncated data for '%s': %d x %d x %d %s%s need %d bytes, found %d",
                    f.array(), grid.nx(), grid.ny(), grid.nz(), type.label(), c > 1 ? " x " + c + " components" : "", needed, got));
        }
        return volume(file, grid, f, values);
    }

    /** The volume of field {@code f} from decoded samples (n x components, interleaved); for readers that hold them in memory. */
    public static Volume fromInterleaved(Path file, Grid grid, FieldInfo f, float[] samples) throws FileFormatException {
        int c = f.components();
        if (c == 1) {
            return volume(file, grid, f, samples);
        }
        float[] values = allocate(file, grid);
        for (int i = 0; i < values.length; i++) {
            values[i] = pick(samples, i * c, c, f.component());
        }
        return volume(file, grid, f, values);
    }

    private static float pick(float[] s, int at, int c, int component) {
        if (component != FieldInfo.MAGNITUDE) {
            return s[at + component];
        }
        double sum = 0;
        for (int k = 0; k < c; k++) {
            sum += (double) s[at + k] * s[at + k];
        }
        return (float) Math.sqrt(sum);
    }

    private static long magnitude(ReadableByteChannel in, DataType type, ByteOrder order, int c, float[] dest, LoadProgress progress)
            throws IOException {
        float[] chunk = new float[MAGNITUDE_CHUNK * c];
        long got = 0;
        int at = 0;
        while (at < dest.length) {
            int tuples = Math.min(MAGNITUDE_CHUNK, dest.length - at);
            float[] part = tuples == MAGNITUDE_CHUNK ? chunk : new float[tuples * c];
            long r = SampleDecoder.decode(in, type, order, part, 0, 1, LoadProgress.NONE);
            got += r;
            int whole = (int) Math.min(tuples, r / ((long) type.bytesPerSample() * c));
            for (int i = 0; i < whole; i++) {
                dest[at + i] = pick(part, i * c, c, FieldInfo.MAGNITUDE);
            }
            at += tuples;
            progress.update(at / (double) dest.length);
            if (whole < tuples) {
                break;
            }
        }
        return got;
    }

    private static Volume volume(Path file, Grid grid, FieldInfo f, float[] values) throws FileFormatException {
        DataType t = f.component() == FieldInfo.MAGNITUDE ? DataType.FLOAT : f.type();
        try {
            return new Volume(f.name(), t, grid, values);
        } catch (IllegalArgumentException e) {
            throw new FileFormatException(file, e.getMessage(), e);
        }
    }
}
