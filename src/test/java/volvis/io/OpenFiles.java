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

    /** The number of open descriptors; the test is skipped where the system does not list them. */
    static long count() throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(FDS), "no /proc/self/fd on this system");
        try (Stream<Path> s = Files.list(FDS)) {
            return s.count();
        }
    }
}
