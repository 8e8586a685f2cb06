package volvis.io;

import java.io.IOException;
import java.nio.file.Path;

/** A file that cannot be read. The message is one line: the file, then what is wrong. */
public class FileFormatException extends IOException {
    private final Path file;

    public FileFormatException(Path file, String problem) {
        super(file + ": " + problem);
        this.file = file;
    }

    public FileFormatException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
        this.file = file;
    }

    public Path file() {
        return file;
    }
}
