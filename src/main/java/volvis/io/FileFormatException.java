package volvis.io;

import java.io.IOException;
import java.nio.file.Path;

/**
 * A file that cannot be read. The message is one line: the file, then what is wrong. Line breaks in
 * the problem (a quoted piece of a damaged file often holds some) become spaces, so that the contract
 * holds whatever a reader quotes.
 */
public class FileFormatException extends IOException {
    private final Path file;

    public FileFormatException(Path file, String problem) {
        super(file + ": " + oneLine(problem));
        this.file = file;
    }

    public FileFormatException(Path file, String problem, Throwable cause) {
        super(file + ": " + oneLine(problem), cause);
        this.file = file;
    }

    private static String oneLine(String problem) {
        return problem == null ? "null" : problem.replaceAll("\\R", " ");
    }

    public Path file() {
        return file;
    }
}
