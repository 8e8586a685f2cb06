package volvis.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Assumptions;

/** The process's open file descriptors (Linux's /proc/self/fd), for tests that a read leaves no file open. */
final class OpenFiles {
    private static final Path FDS = Path.of("/proc/self/fd");

    private OpenFiles() {
    }

    /**
     * Asserts that no more descriptors are open than {@code expected}. Another thread of the test run may
     * hold one for a moment (a font, a class file), so a count above it is looked at again for up to a
     * second before it fails; a file left open stays open.
     */
    static void assertAtMost(long expected, String what) throws IOException {
        long n = count();
        for (int i = 0; i < 50 && n > expected; i++) {
            try {
                Thread.sleep(20);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
            n = count();
        }
        if (n > expected) {
            throw new AssertionError(what + ": " + n + " files open, expected at most " + expected);
        }
    }

    /** The number of open descriptors; the test is skipped where the system does not list them. */
    static long count() throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(FDS), "no /proc/self/fd on this system");
        try (Stream<Path> s = Files.list(FDS)) {
            return s.count();
        }
    }
}
