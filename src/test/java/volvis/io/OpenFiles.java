package volvis.io;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;

/**
 * The files of a folder the process holds open, from Linux's /proc/self/fd, for tests that a read leaves
 * none of its files open. Only descriptors that point into the folder count, so that what other threads
 * of the test run open (fonts, class files) cannot disturb the count.
 */
final class OpenFiles {
    private static final Path FDS = Path.of("/proc/self/fd");

    private OpenFiles() {
    }

    /** The open descriptors of files under {@code dir}; the test is skipped where the system does not list them. */
    static long under(Path dir) throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(FDS), "no /proc/self/fd on this system");
        Path real = dir.toRealPath();
        long n = 0;
        try (DirectoryStream<Path> fds = Files.newDirectoryStream(FDS)) {
            for (Path fd : fds) {
                try {
                    if (Files.readSymbolicLink(fd).startsWith(real)) {
                        n++;
                    }
                } catch (IOException e) {
                    // closed while listed: not open
                }
            }
        }
        return n;
    }
}
