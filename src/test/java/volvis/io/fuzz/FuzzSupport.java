package volvis.io.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.stream.Stream;
import java.util.zip.GZIPInputStream;
import java.util.zip.GZIPOutputStream;
import volvis.TestData;
import volvis.io.Dataset;
import volvis.io.FieldInfo;
import volvis.io.FileFormatException;
import volvis.io.LoadProgress;
import volvis.io.VolumeIO;
import volvis.volume.DataType;

/**
 * What the fuzz targets share: a scratch folder the inputs are written to, the one check every
 * target makes (open through {@link VolumeIO#open}, read every field of every step, and accept no
 * failure but a one-line {@link FileFormatException} naming a file), and seed builders.
 *
 * <p>Detached formats (a header and a data file) take one input holding both, cut at
 * {@link #DATA_MARK}: the bytes before it are the header, the bytes after it the data file.
 */
final class FuzzSupport {
    /** Separates a detached header from its data file in one fuzz input. */
    static final byte[] DATA_MARK = "\n@@DATA@@\n".getBytes(StandardCharsets.ISO_8859_1);

    /** Longest an input may take to open and read before it counts as a hang. */
    static final int DEADLINE_SECONDS = 5;

    private static Path scratch;
    private static ExecutorService workerPool;
    private static volatile Thread workerThread;

    private FuzzSupport() {
    }

    /** An empty scratch folder for one input (the same folder each time, emptied: inputs run one at a time). */
    static synchronized Path freshDir() {
        try {
            if (scratch == null) {
                scratch = Files.createTempDirectory("volvis-fuzz");
                // deleteOnExit cannot remove a folder that still holds the last input: the whole folder goes at the end
                Path made = scratch;
                Runtime.getRuntime().addShutdownHook(new Thread(() -> {
                    try {
                        empty(made);
                        Files.deleteIfExists(made);
                    } catch (IOException | UncheckedIOException e) {
                        // a scratch folder left in the temporary directory is all that is lost
                    }
                }, "volvis-fuzz-scratch"));
            } else {
                empty(scratch);
            }
            return scratch;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Deletes everything inside {@code dir}, leaving it empty. */
    private static void empty(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                if (!p.equals(dir)) {
                    Files.delete(p);
                }
            }
        }
    }

    static Path write(Path file, byte[] bytes) {
        try {
            Files.write(file, bytes);
            return file;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Opens {@code file} as the product does and reads every field of every step. Success, or a
     * {@link FileFormatException} whose message is one line starting with a path under {@code dir}
     * (the file opened or one it refers to), are the only outcomes allowed; anything else escapes
     * and is a finding.
     */
    static void openAndReadAll(Path file, Path dir) throws IOException {
        withinDeadline(() -> {
            openAndReadAllNow(file, dir);
            return null;
        });
    }

    /**
     * Runs {@code work} on a worker thread and fails if it takes longer than {@link #DEADLINE_SECONDS}
     * (a hang), with the worker's stack in the message. This is the per-input timeout: Jazzer takes
     * its own from {@code @Timeout}, but JUnit applies that also to the first invocation, which
     * installs Jazzer's agent and alone takes about 5 s.
     */
    static void withinDeadline(Callable<Void> work) throws IOException {
        ExecutorService w = worker();
        Future<Void> f = w.submit(work);
        try {
            f.get(DEADLINE_SECONDS, TimeUnit.SECONDS);
        } catch (TimeoutException e) {
            StringBuilder stack = new StringBuilder();
            for (StackTraceElement el : workerThread.getStackTrace()) {
                stack.append("\n\tat ").append(el);
            }
            f.cancel(true);
            synchronized (FuzzSupport.class) {
                workerPool = null; // the stuck thread is abandoned
            }
            throw new AssertionError("input not done after " + DEADLINE_SECONDS + " s (a hang?); the reader was at:" + stack);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new java.io.InterruptedIOException("interrupted");
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof IOException io) {
                throw io;
            }
            if (c instanceof RuntimeException r) {
                throw r;
            }
            if (c instanceof Error err) {
                throw err;
            }
            throw new AssertionError(c);
        }
    }

    private static synchronized ExecutorService worker() {
        if (workerPool == null) {
            workerPool = Executors.newSingleThreadExecutor(r -> {
                Thread t = new Thread(r, "fuzz-input");
                t.setDaemon(true);
                workerThread = t;
                return t;
            });
        }
        return workerPool;
    }

    private static void openAndReadAllNow(Path file, Path dir) throws IOException {
        try {
            Dataset d = VolumeIO.open(file);
            assertFalse(d.fields().isEmpty(), "a dataset has a field");
            assertTrue(d.steps() >= 1, "a dataset has a step");
            for (FieldInfo f : d.fields()) {
                for (int s = 0; s < d.steps(); s++) {
                    assertEquals(d.grid().voxelCount(), d.read(f.name(), s, LoadProgress.NONE).voxelCount(),
                            "field " + f.name() + " of step " + s + " is on the grid");
                }
            }
        } catch (FileFormatException e) {
            assertNamesFile(e, dir);
        }
    }

    /** The format error's contract: one line, starting with the file it is about, a file under {@code dir}. */
    static void assertNamesFile(FileFormatException e, Path dir) {
        String m = e.getMessage();
        assertTrue(m.indexOf('\n') < 0 && m.indexOf('\r') < 0, () -> "message on one line: " + m);
        assertTrue(m.startsWith(e.file() + ": "), () -> "message starts with the file: " + m);
        Path f = e.file().toAbsolutePath().normalize();
        assertTrue(f.startsWith(dir.toAbsolutePath().normalize()), () -> "message names a file of the input: " + m);
    }

    // ---- detached inputs ----

    static byte[] join(byte[] header, byte[] data) {
        return concat(header, DATA_MARK, data);
    }

    /** Position of {@link #DATA_MARK} in {@code input}, or -1. */
    static int markAt(byte[] input) {
        outer:
        for (int i = 0; i + DATA_MARK.length <= input.length; i++) {
            for (int j = 0; j < DATA_MARK.length; j++) {
                if (input[i + j] != DATA_MARK[j]) {
                    continue outer;
                }
            }
            return i;
        }
        return -1;
    }

    static byte[] before(byte[] input, int mark) {
        return Arrays.copyOfRange(input, 0, mark);
    }

    static byte[] after(byte[] input, int mark) {
        return Arrays.copyOfRange(input, mark + DATA_MARK.length, input.length);
    }

    // ---- seeds ----

    /**
     * A shared dataset's bytes, or null when the shared datasets are absent (then only the built
     * seeds run; under CI=true their absence fails, as for every other test that uses them).
     */
    static byte[] shared(String relative) {
        Path dir = Paths.get(System.getProperty("volvis.datasets", "../shared/datasets"));
        if (!Files.isDirectory(dir) && !TestData.underCi()) {
            return null;
        }
        try {
            return Files.readAllBytes(TestData.dataset(relative));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A shared bench file's bytes, or null where it is absent off CI ({@link volvis.TestData#bench}: a failure under CI). */
    static byte[] sharedBench(String name) {
        Path f = volvis.TestData.bench(name);
        try {
            return f != null ? Files.readAllBytes(f) : null;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.ISO_8859_1);
    }

    static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            o.writeBytes(p);
        }
        return o.toByteArray();
    }

    static byte[] gzip(byte[] b) {
        try {
            ByteArrayOutputStream o = new ByteArrayOutputStream();
            try (GZIPOutputStream z = new GZIPOutputStream(o)) {
                z.write(b);
            }
            return o.toByteArray();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    static byte[] gunzipHead(byte[] b, int n) {
        try (InputStream in = new GZIPInputStream(new java.io.ByteArrayInputStream(b))) {
            return in.readNBytes(n);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** {@code n} samples of {@code type}, a ramp 0, 1, 2 ... in {@code order}. */
    static byte[] ramp(DataType type, int n, ByteOrder order) {
        ByteBuffer b = ByteBuffer.allocate(n * type.bytesPerSample()).order(order);
        for (int i = 0; i < n; i++) {
            switch (type) {
                case BYTE, CHAR -> b.put((byte) i);
                case SHORT, USHORT -> b.putShort((short) i);
                case INT, UINT -> b.putInt(i);
                case LONG, ULONG -> b.putLong(i);
                case FLOAT -> b.putFloat(i);
                case DOUBLE -> b.putDouble(i);
            }
        }
        return b.array();
    }

    static double[] rampValues(int n) {
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = i;
        }
        return v;
    }

    static List<byte[]> list() {
        return new ArrayList<>();
    }
}
